# export: the CSV is exactly the data the chart shows (the rows of the plot
# record), for every chart; export needs no gnuplot (issue 6)
. tests/lib.sh
D=tests/out/export.$$
mkdir -p $D
KSABS=$(cd "$(dirname "$KS")" && pwd)/$(basename "$KS")
charts='roll springs cg gradient|0|2|0.5 geometry geometry|rear geometry|RR sweep'
set -- -v $V --json -e 'corner 3 model=linkage' -e 'sweep front.N1 y 600 700 25'
n=0
for c in $charts; do
  w=$(echo "$c" | tr '|' ' ')
  n=$((n + 1))
  set -- "$@" -e "export $w to $D/$n.csv"
done
# without gnuplot on PATH
PATH=/nonexistent "$KSABS" "$@" > $D/export.jsonl 2> $D/err || fail "export without gnuplot: $(cat $D/err)"
if command -v gnuplot >/dev/null 2>&1; then
  set -- -v $V --json -e 'corner 3 model=linkage' -e 'sweep front.N1 y 600 700 25'
  for c in $charts; do set -- "$@" -e "plot $(echo "$c" | tr '|' ' ') to terminal"; done
  expect_exit 0 $KS "$@"
  out > $D/plot.jsonl
fi
D=$D lua5.4 - <<'LUA' || fail "exported CSV differs from the chart's rows"
local json = dofile("tests/json.lua")
local D = os.getenv("D")
local function lines(f)
  local r = {}
  local h = io.open(D .. "/" .. f)
  if not h then return nil end
  for l in h:lines() do r[#r + 1] = json.decode(l) end
  h:close()
  return r
end
local ex, pl = lines("export.jsonl"), lines("plot.jsonl")
local counts = { geometry = 0 }
for i = 1, 8 do
  local e = ex[2 + i]
  assert(e.file == D .. "/" .. i .. ".csv", "export record file")
  local head, rows = nil, {}
  for l in io.lines(e.file) do
    local f = {}
    for v in (l .. ","):gmatch("([^,]*),") do f[#f + 1] = v end
    if head then rows[#rows + 1] = f else head = f end
  end
  assert(#rows == e.rows and #rows > 0, "rows of " .. e.file)
  assert(table.concat(head, ",") == table.concat(e.columns, ","), "columns of " .. e.file)
  if pl then
    local p = pl[2 + i]
    assert(p.chart == e.exported, "plot and export of the same chart")
    assert(#p.rows == #rows, e.exported .. ": plot rows " .. #p.rows .. ", csv rows " .. #rows)
    for r, row in ipairs(p.rows) do
      for k, key in ipairs(head) do
        local want, got = row[key], rows[r][k]
        if type(want) == "number" then
          assert(math.abs(tonumber(got) - want) <= 1e-9 * math.max(1, math.abs(want)),
            string.format("%s row %d %s: csv %s, chart %.17g", e.exported, r, key, got, want))
        else
          assert(got == '"' .. want .. '"', string.format("%s row %d %s: csv %s, chart %s", e.exported, r, key, got, want))
        end
      end
    end
  end
end
-- whole vehicle, one axle, one corner
local function corners(i)
  local set = {}
  for l in io.lines(D .. "/" .. i .. ".csv") do local c = l:match('^"[^"]*","(%u%u)"') if c then set[c] = true end end
  local t = {} for c in pairs(set) do t[#t + 1] = c end table.sort(t) return table.concat(t, " ")
end
assert(corners(5) == "FL FR RL RR" and corners(6) == "RL RR" and corners(7) == "RR", "geometry selections")
-- the sweep's x column is the swept coordinate
local f = io.open(D .. "/8.csv"); local h = f:read("l"); f:close()
assert(h == "y_mm,K_FL_N_per_mm,ratio_FL,K_FR_N_per_mm,ratio_FR,roll_deg,pitch_deg", "sweep header " .. h)
LUA
rm -rf $D
finish
