# plot mc and export mc: the histogram of the last mc, of its
# first quantity unless one is named: its bins cover the samples' range,
# its counts add up to the samples solved, its mean is mc's mean to within
# half a bin; another quantity by name (plot mc: mc_plot.sh); no mc yet
# or a quantity mc did not take is refused.
. tests/lib.sh
scratch mc_chart
MC='mc 200 seed=3 quantities=roll,K_FL'
expect_exit 0 $KS -v $V --json -e "$MC" -e "export mc $T/roll.csv" -e "export mc K_FL $T/k.csv"
head -n 1 /tmp/ks_out.$$ > "$T/mc.json"
head -n 1 "$T/roll.csv" | grep -qx 'value,count' || fail "the header: $(head -n 1 "$T/roll.csv")"
ks_lua "$T/mc.json" "$T/roll.csv" "$T/k.csv" <<'LUA' || fail "the histograms of export mc"
local json = dofile("tests/json.lua")
local f = assert(io.open(arg[1])); local mc = json.decode(f:read("a")); f:close()
local function hist(path)
  local rows, n, sum = {}, 0, 0
  for line in io.lines(path) do
    local v, c = line:match("^([^,]+),(%d+)$")
    if v then rows[#rows + 1] = { tonumber(v), tonumber(c) }; n = n + tonumber(c); sum = sum + tonumber(v) * tonumber(c) end
  end
  return rows, n, sum / n
end
assert(mc.solved == 200, "200 samples solved")
for _, q in ipairs({ { arg[2], "roll" }, { arg[3], "K_FL" } }) do
  local rows, n, mean = hist(q[1])
  local st = mc.statistics[q[2]]
  local w = rows[2][1] - rows[1][1]
  assert(#rows == 30, q[2] .. ": 30 bins, not " .. #rows)
  assert(n == 200, string.format("%s: the counts add up to %d, not the 200 samples", q[2], n))
  assert(rows[1][1] - w / 2 <= st.min + 1e-9 * math.abs(st.min) and rows[#rows][1] + w / 2 >= st.max - 1e-9 * math.abs(st.max),
    string.format("%s: the bins %.6f..%.6f do not cover min %.6f max %.6f", q[2], rows[1][1], rows[#rows][1], st.min, st.max))
  assert(math.abs(mean - st.mean) <= w / 2, string.format("%s: the histogram's mean %.6f, mc's %.6f", q[2], mean, st.mean))
end
-- the roll of the paper's vehicle at AY 3, spread by the default 0.5 mm tolerance
assert(math.abs(mc.statistics.roll.mean - 3.0526) < 0.002, "mean roll near 3.0526: " .. mc.statistics.roll.mean)
LUA
expect_exit 1 $KS -v $V -e "export mc $T/none.csv"
expect_err_match 'export mc: no mc yet \(run mc N first\)'
[ -e "$T/none.csv" ] && fail "export mc without an mc wrote a file"
expect_exit 1 $KS -v $V -e "$MC" -e "export mc pitch $T/bad.csv"
expect_err_match "export mc: the last mc has no quantity 'pitch'"
# the design's nominal is drawn while the model is the one the mc scattered
# (its corner 3 roll, 3.0526 deg); changed since, none and the reason; undone, back
expect_exit 0 $KS -v $V --json -e 'mc 20 quantities=roll' -e "plot mc roll to $T/n0.svg" -e 'set front.N3 dz=28' \
  -e "plot mc roll to $T/n1.svg" -e undo -e "plot mc roll to $T/n2.svg"
out > "$T/nominal.jsonl"
T=$T ks_lua <<'LUA' || fail "plot mc's nominal after a change"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/nominal.jsonl")
assert(math.abs(r[2].nominal - 3.0526) < 5e-5 and math.abs(r[6].nominal - r[2].nominal) == 0, "the nominal, and after undo")
assert(r[4].nominal == nil and r[4].nominal_failed:match("^the model has changed since the mc"), "changed since the mc")
LUA
finish
