# The baseline on every chart of curves: with a baseline pinned, plot travel,
# steer, gradient, loads, pitch, forces and sweep draw the baseline's curves
# beside the live model's.  The data: each row holds baseline_KEY beside KEY,
# and the baseline's columns are the curves of the baseline's file plotted
# alone, the live ones those of the changed design (saved) plotted alone; the
# CSV of export holds them too.  The drawing: each baseline series dashed, in
# its curve's colour, on its axis, "..., baseline" in the key (the script a
# stand-in gnuplot keeps; charts_render.sh has a real gnuplot draw them).
. tests/lib.sh
scratch charts_baseline
export KINESTAT_INIT=
. tests/charts_baseline_lib.sh
charts='plot travel front -40 40 10|plot steer -30 30 10|plot gradient 0 6 1|plot loads 0 6 2|plot pitch -6 6 2|plot forces FL ay 0 6 2|plot sweep|plot sweep'
# each chart as: the live model with the baseline, the baseline's file alone, the changed design alone
run() { # OUT PRE...
  o=$1; shift
  set -- "$@" -e 'plot travel front -40 40 10 to terminal' -e 'plot steer -30 30 10 to terminal' \
    -e 'plot gradient 0 6 1 to terminal' -e 'plot loads 0 6 2 to terminal' -e 'plot pitch -6 6 2 to terminal' \
    -e 'plot forces FL ay 0 6 2 to terminal' -e 'sweep ay 0 6 2' -e 'plot sweep to terminal' \
    -e 'sweep front.N3 z 660 700 10' -e 'plot sweep to terminal' -e 'export travel front -40 40 10 '"$T/$o.csv"
  expect_exit 0 fake "$KS" --json "$@"
  grep '"terminal":' /tmp/ks_out.$$ > "$T/$o.jsonl"
}
run both -v "$V" -e baseline -e 'set front.N3 dz=+28' -e 'set front.N7 dy=+2' -e "save $T/changed.lua"
mv "$T/gp" "$T/both.gp"
mkdir "$T/gp"
run changed -v "$T/changed.lua"
run alone -v "$V"
ks_lua "$T" <<'LUA' || fail "the baseline's curves"
local t = dofile("tests/rows.lua")
local both, alone, changed = t.lines(arg[1] .. "/both.jsonl"), t.lines(arg[1] .. "/alone.jsonl"), t.lines(arg[1] .. "/changed.jsonl")
assert(#both == 8 and #alone == 8 and #changed == 8, "8 charts each: " .. #both .. " " .. #alone .. " " .. #changed)
for i = 1, 8 do
  local b, a, c = both[i], alone[i], changed[i]
  assert(b.chart == a.chart and b.baseline and b.baseline:match("as loaded from"), b.chart .. ": no baseline said")
  assert(a.baseline == nil, a.chart .. " alone: a baseline")
  assert(#b.rows == #a.rows and #b.rows == #c.rows and #b.rows >= 4, b.chart .. ": the rows " .. #b.rows)
  local n, moved = 0, 0
  for r, row in ipairs(b.rows) do
    for k, v in pairs(a.rows[r]) do
      if type(v) == "number" and k ~= b.x then
        local bv = row["baseline_" .. k]
        t.near(bv, v, 1e-9 * math.max(1, math.abs(v)), b.chart .. " row " .. r .. " baseline_" .. k)
        t.near(row[k], c.rows[r][k], 1e-9 * math.max(1, math.abs(v)), b.chart .. " row " .. r .. " " .. k)
        if math.abs(row[k] - bv) > 1e-6 then moved = moved + 1 end
        n = n + 1
      end
    end
    assert(row[b.x] == a.rows[r][b.x], b.chart .. ": the abscissa")
  end
  assert(n >= 8 and moved > 0, b.chart .. ": " .. n .. " values, " .. moved .. " changed")
end
-- the figures: the travel sheet's roll centre at 0 mm is the paper's 50.16 mm in the baseline
t.near(both[1].rows[5].baseline_roll_centre_height_mm, 50.16, 5e-3, "the baseline's roll centre at 0")
assert(math.abs(both[1].rows[9].toe_deg - both[1].rows[9].baseline_toe_deg) > 0.005, "the tie rod moved: another toe at 40 mm")
-- export writes what plot draws
local csv, head = t.csv(arg[1] .. "/both.csv")
assert(table.concat(head, " ") == "travel_mm camber_deg toe_deg roll_centre_height_mm baseline_camber_deg "
  .. "baseline_toe_deg baseline_roll_centre_height_mm", table.concat(head, " "))
for r, row in ipairs(csv) do t.near(row.baseline_toe_deg, both[1].rows[r].baseline_toe_deg, 1e-8, "CSV baseline toe") end
LUA
# the scripts: each baseline series after its curve, dashed, in its colour, on its axis
i=0
for c in travel steer gradient loads pitch forces sweep sweep; do
  s="$T/both.gp/script.$i"; i=$((i + 1))
  grep -q ', baseline' "$s" || { fail "$c: no baseline in the key: $(grep title "$s" | head -3)"; continue; }
  baseline_series "$c" "$s" 1 || fail "$c: the baseline's series"
done
# without a baseline none
[ "$(ls "$T/gp" | wc -l)" = 16 ] || fail "the charts alone: $(ls "$T/gp" | wc -l) scripts"
grep -l 'baseline' "$T"/gp/* && fail "a chart without a baseline draws one"
finish
