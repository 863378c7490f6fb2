# plot mc: gnuplot draws the histogram of the last mc's first
# quantity, or of one named, to a PNG file; the chart's record has the
# histogram's rows (its counts add up to the samples).
. tests/lib.sh
need gnuplot
scratch mc_plot
MC='mc 200 seed=3 quantities=roll,K_FL'
expect_exit 0 $KS -v $V --json -e "$MC" -e "plot mc to $T/mc.png" -e "plot mc K_FL to $T/k.png"
for f in mc k; do
  [ "$(head -c 4 "$T/$f.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "plot mc: no PNG in $f.png"
done
ks_lua /tmp/ks_out.$$ <<'LUA' || fail "plot mc's records"
local json = dofile("tests/json.lua")
local r = {}
for line in io.lines(arg[1]) do r[#r + 1] = json.decode(line) end
for i = 2, 3 do
  local n = 0
  for _, row in ipairs(r[i].rows) do n = n + row.count end
  assert(n == 200, string.format("plot mc %d: the counts add up to %d", i - 1, n))
end
LUA
finish
