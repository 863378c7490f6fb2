# export: a CSV for every chart, its header the record's columns, its rows
# counted in the record; export needs no gnuplot (a CSV is
# the chart's data for a machine without it)
. tests/lib.sh
D=build/tests/out/export.$$
mkdir -p $D
charts='roll springs cg gradient|0|2|0.5 geometry geometry|rear geometry|RR sweep'
set -- -v $V --json -e 'corner 3 model=linkage' -e 'sweep front.N1 y 600 700 25'
n=0
for c in $charts; do
  w=$(echo "$c" | tr '|' ' ')
  n=$((n + 1))
  set -- "$@" -e "export $w to $D/$n.csv"
done
# without gnuplot on PATH (that each CSV holds the rows of its chart's plot
# record is checked in tests/cli/plot.sh, which needs gnuplot)
PATH=/nonexistent "$KSABS" "$@" > $D/export.jsonl 2> $D/err || fail "export without gnuplot: $(cat $D/err)"
D=$D ks_lua <<'LUA' || fail "exported CSV differs from its record"
local json = dofile("tests/json.lua")
local D = os.getenv("D")
local ex = {}
for l in io.lines(D .. "/export.jsonl") do ex[#ex + 1] = json.decode(l) end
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
