# The baseline on the charts that are not curves against a range: with a
# baseline pinned, plot gg draws the baseline's contour lines, the
# cornering iterations' charts (roll, springs, cg) the baseline solved at
# the same AY, plot geometry the baseline's linkage and hardpoints, and
# plot mc the design's and the baseline's nominal values.  The data: the
# baseline's columns (baseline_roll_deg, baseline_x_mm, baseline_nominal)
# are the same charts made of the baseline's file alone, the live ones
# those of the changed design (saved) alone; the nominals are the corner
# solve's roll of each file; the CSV of export holds them.  The drawing:
# dashed, in the curve's colour, "..., baseline" in the key; in a real
# gnuplot to PNG and to an 80x24 terminal.
. tests/lib.sh
need gnuplot
scratch charts_baseline_more
export KINESTAT_INIT=
. tests/charts_baseline_lib.sh
# each chart: the live model with the baseline, the baseline's file alone, the changed design alone
run() { # OUT PRE...
  o=$1; shift
  set -- "$@" -e 'plot gg 4 4 2 to terminal' -e 'corner 5' -e 'plot roll to terminal' -e 'plot springs to terminal' \
    -e 'plot cg to terminal' -e 'plot geometry FL to terminal' -e 'mc 40 tol=0.5 quantities=roll,K_FL' \
    -e 'plot mc roll to terminal' -e 'plot mc K_FL to terminal' \
    -e "export gg 4 4 2 $T/$o.gg.csv" -e "export geometry FL $T/$o.geo.csv" -e "export mc roll $T/$o.mc.csv"
  expect_exit 0 fake "$KS" --json "$@"
  grep '"terminal":' /tmp/ks_out.$$ > "$T/$o.jsonl"
  grep '"iterations":' /tmp/ks_out.$$ | head -1 > "$T/$o.corner.jsonl"
}
run both -v "$V" -e baseline -e 'set front.N3 dz=+28' -e 'set front.N7 dy=+2' -e "save $T/changed.lua"
mv "$T/gp" "$T/both.gp"
mkdir "$T/gp"
run changed -v "$T/changed.lua"
run alone -v "$V"
ks_lua "$T" <<'LUA' || fail "the baseline's charts"
local t = dofile("tests/rows.lua")
local d = arg[1]
local both, alone, changed = t.lines(d .. "/both.jsonl"), t.lines(d .. "/alone.jsonl"), t.lines(d .. "/changed.jsonl")
assert(#both == 7 and #alone == 7 and #changed == 7, "7 charts each: " .. #both .. " " .. #alone .. " " .. #changed)
local function tol(v) return 1e-9 * math.max(1, math.abs(v)) end
-- gg, roll, springs, cg, geometry: every number of each row, the baseline's beside the live one
for i = 1, 5 do
  local b, a, c = both[i], alone[i], changed[i]
  assert(b.chart == a.chart and b.baseline and b.baseline:match("as loaded from"), b.chart .. ": no baseline said")
  assert(a.baseline == nil, a.chart .. " alone: a baseline")
  assert(#b.rows == #a.rows and #b.rows == #c.rows and #b.rows >= 5, b.chart .. ": the rows " .. #b.rows .. " "
    .. #a.rows .. " " .. #c.rows)
  local n, moved = 0, 0
  for r, row in ipairs(b.rows) do
    for k, v in pairs(a.rows[r]) do
      if type(v) == "number" and k ~= b.x and k ~= b.y and k ~= "segment" then
        local bv = row["baseline_" .. k]
        t.near(bv, v, tol(v), b.chart .. " row " .. r .. " baseline_" .. k)
        t.near(row[k], c.rows[r][k], tol(v), b.chart .. " row " .. r .. " " .. k)
        if math.abs(row[k] - bv) > 1e-6 then moved = moved + 1 end
        n = n + 1
      elseif type(v) ~= "number" or k == b.x or k == b.y then
        assert(row[k] == v, b.chart .. " row " .. r .. ": " .. k)
      end
    end
    for k in pairs(row) do -- no baseline of the abscissa, the ordinate or a segment's number
      assert(not (k:match("^baseline_") and a.rows[r][k:sub(10)] == nil), b.chart .. ": " .. k)
    end
  end
  assert(n >= 10 and moved > 0, b.chart .. ": " .. n .. " values, " .. moved .. " changed")
end
-- the figures: N3 of the baseline where the paper has it (z 672 mm), the live one 28 mm higher
local geo, seen = both[5], 0
for _, row in ipairs(geo.rows) do
  if row.element == "hardpoints" and row.point == "N3" then
    t.near(row.baseline_z_mm, 672, 1e-9, "the baseline's N3 z")
    t.near(row.z_mm, 700, 1e-9, "the live N3 z")
    seen = seen + 1
  end
end
assert(seen == 1, "N3 among the hardpoints: " .. seen)
-- the cornering: the baseline solved at the live AY, as many iterations as alone
assert(both[2].ay == 5 and #both[2].rows == #alone[2].rows, "the roll chart's iterations")
-- mc: the nominals are each design's corner solve at AY 5 (the roll) and its K_FL; the samples are the live design's
local cb, ca = t.lines(d .. "/changed.corner.jsonl")[1], t.lines(d .. "/alone.corner.jsonl")[1]
for i = 6, 7 do
  local b, a, c = both[i], alone[i], changed[i]
  assert(b.baseline and a.baseline == nil, b.quantity .. ": the baseline said")
  t.near(b.baseline_nominal, a.nominal, tol(a.nominal), b.quantity .. ": the baseline's nominal")
  t.near(b.nominal, c.nominal, tol(c.nominal), b.quantity .. ": the nominal")
  assert(a.baseline_nominal == nil and c.baseline_nominal == nil, b.quantity .. ": a baseline's nominal alone")
  for r, row in ipairs(b.rows) do
    assert(row.count == c.rows[r].count and row.baseline_nominal == b.baseline_nominal and row.nominal == b.nominal,
      b.quantity .. " row " .. r)
  end
  assert(math.abs(b.nominal - b.baseline_nominal) > 1e-4, b.quantity .. ": the change moves it")
end
-- the lines where the nominals are (the scripts of plot mc roll, plot mc K_FL)
for i = 6, 7 do
  local f = assert(io.open(d .. "/both.gp/script." .. (i - 1)))
  local gp = f:read("a")
  f:close()
  local x10, x11 = gp:match("set arrow 10 from ([-0-9.e]+),"), gp:match("set arrow 11 from ([-0-9.e]+),")
  t.near(tonumber(x10), both[i].nominal, 1e-6 * math.max(1, math.abs(both[i].nominal)), both[i].quantity .. ": the nominal's line")
  t.near(tonumber(x11), both[i].baseline_nominal, 1e-6 * math.max(1, math.abs(both[i].nominal)),
    both[i].quantity .. ": the baseline's nominal's line")
end
t.near(both[6].baseline_nominal, ca.roll_deg, 1e-9, "the baseline's nominal roll: its corner 5")
t.near(both[6].nominal, cb.roll_deg, 1e-9, "the nominal roll: the changed design's corner 5")
-- export writes what plot draws
local gg, head = t.csv(d .. "/both.gg.csv")
assert(table.concat(head, " ") == "ax ay roll_deg pitch_deg baseline_roll_deg baseline_pitch_deg", table.concat(head, " "))
for r, row in ipairs(gg) do t.near(row.baseline_pitch_deg, both[1].rows[r].baseline_pitch_deg, 1e-8, "CSV gg") end
local geo_csv, gh = t.csv(d .. "/both.geo.csv")
assert(table.concat(gh, " "):match("x_mm y_mm z_mm baseline_x_mm baseline_y_mm baseline_z_mm$"), table.concat(gh, " "))
assert(#geo_csv == #geo.rows, "CSV geometry rows")
local mc, mh = t.csv(d .. "/both.mc.csv")
assert(table.concat(mh, " ") == "value count nominal baseline_nominal", table.concat(mh, " "))
t.near(mc[1].baseline_nominal, both[6].baseline_nominal, 1e-8, "CSV mc")
LUA
# the scripts
s="$T/both.gp"
# gg: the baseline's lines at the live ones' levels, in their colours, dashed, unlabelled
grep -q "^set linetype 1 lc rgb '#1f77b4' lw 1.5$" "$s/script.0" && grep -q "^set linetype 2 lc rgb '#d62728' lw 1.5$" "$s/script.0" &&
  grep -q "^set linetype 3 lc rgb '#1f77b4' lw 1.2 dt 2$" "$s/script.0" && grep -q "^set linetype 4 lc rgb '#d62728' lw 1.2 dt 2$" "$s/script.0" ||
  fail "gg: the baseline's line types: $(grep linetype "$s/script.0")"
[ "$(grep -c 'levels discrete' "$s/script.0")" = 4 ] || fail "gg: four sets of levels"
[ "$(grep 'levels discrete' "$s/script.0" | sed -n 1p)" = "$(grep 'levels discrete' "$s/script.0" | sed -n 3p)" ] ||
  fail "gg: the baseline's roll at other levels: $(grep 'levels discrete' "$s/script.0")"
grep -q 'tc lt [34]' "$s/script.0" && fail "gg: the baseline's levels labelled"
grep -q "\$c2 using 1:2 with lines lt 3 title 'roll, baseline" "$s/script.0" &&
  grep -q "\$c3 using 1:2 with lines lt 4 title 'pitch, baseline" "$s/script.0" || fail "gg: the baseline's key"
# roll, springs, cg: each baseline series after its curve, dashed, in its colour, on its axis
for i in 1 2 3; do
  baseline_series "script $i" "$s/script.$i" 2 || fail "the iterations' baseline"
done
# geometry: the baseline's links and struts dashed, its hardpoints open circles, in one key entry in the terminal
grep -q "with lines lw 1.5 dt 2 lc rgb '#8fc1ea' title 'baseline (dashed, o)'" "$s/script.4" &&
  grep -q "with lines lw 2 dt 2 lc rgb '#f2a3a3' notitle" "$s/script.4" &&
  grep -q "with points pt 6 ps 1.3 lc rgb '#777777' notitle" "$s/script.4" || fail "geometry: the baseline's parts: $(grep '^ *\$e' "$s/script.4")"
# mc: the nominal a solid line, the baseline's dashed, each named in the key with its value
for i in 5 6; do
  grep -q "^set arrow 10 from [-0-9.e]*, graph 0 to [-0-9.e]*, graph 0.95 nohead lw 2 lc rgb '#000000' front$" "$s/script.$i" &&
    grep -q "^set arrow 11 from [-0-9.e]*, graph 0 to [-0-9.e]*, graph 0.95 nohead lw 2 dt 2 lc rgb '#d62728' front$" "$s/script.$i" &&
    grep -q "keyentry with lines lw 2 lc rgb '#000000' title 'nominal [-0-9.]* " "$s/script.$i" &&
    grep -q "keyentry with lines lw 2 dt 2 lc rgb '#d62728' title 'baseline, nominal [-0-9.]* " "$s/script.$i" ||
    fail "mc: the nominals' lines: $(grep -e arrow -e keyentry "$s/script.$i")"
done
# without a baseline none (mc's nominal alone)
[ "$(ls "$T/gp" | wc -l)" = 14 ] || fail "the charts alone: $(ls "$T/gp" | wc -l) scripts"
grep -l 'baseline' "$T"/gp/* && fail "a chart without a baseline draws one"
grep -q '^set arrow 10 ' "$T/gp/script.12" && ! grep -q '^set arrow 11 ' "$T/gp/script.12" || fail "mc alone: its nominal alone"
# a real gnuplot draws them, to PNG and in an 80x24 terminal, the key saying baseline
set -- -v "$V" -e baseline -e 'set front.N3 dz=+28' -e 'set front.N92 dz=+20' -e 'corner 5' -e 'mc 40 tol=0.5 quantities=roll'
for c in "gg 4 4 1" roll springs cg "geometry FL" "geometry" "mc roll"; do
  rm -f "$T/c.png"
  expect_exit 0 env -u DISPLAY -u WAYLAND_DISPLAY "$KS" "$@" -e "plot $c to $T/c.png"
  [ "$(head -c 4 "$T/c.png" 2>/dev/null | od -An -c | tr -d ' ')" = '211PNG' ] || fail "plot $c: no PNG: $(err)"
  expect_exit 0 env -u DISPLAY -u WAYLAND_DISPLAY "$KS" --json "$@" -e "plot $c to terminal size 80x24"
  ks_lua "$(tail -1 /tmp/ks_out.$$)" "$c" <<'LUA' || fail "plot $c in the terminal"
local r = dofile("tests/json.lua").decode(arg[1])
local n, wide, base = 0, 0, false
for l in (r.text .. "\n"):gmatch("([^\n]*)\n") do
  n = n + 1
  if #l > 80 then wide = wide + 1 end
  if l:match("baseline") then base = true end
end
assert(r.terminal == "dumb" and n <= 26 and wide == 0 and base, arg[2] .. ": " .. n .. " rows, " .. wide .. " too wide, baseline " .. tostring(base))
LUA
done
finish
