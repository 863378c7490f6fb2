# steer: the rack of an axle moved on the live model (undoable), and
# steering curves on a copy: road-wheel angles, Ackermann and
# steer ratio; steer 0 changes nothing, +R then -R comes back to 1e-9 mm;
# geometry and corner in the steered position
. tests/lib.sh
expect_exit 0 $KS -v $V --json -e 'geometry' -e 'show hardpoints' -e 'steer 0' -e 'show vehicle' -e 'steer 13.7' \
  -e 'geometry FL' -e 'corner 3.0 check' -e 'steer -13.7' -e 'geometry' -e 'show hardpoints' -e 'show vehicle' \
  -e 'undo' -e 'undo' -e 'show vehicle' -e 'steer 10' -e 'steer curve -20 20 0.5' -e 'show vehicle' -e 'steer 5 axle=rear'
out > build/tests/out/steer.jsonl
ks_lua <<'LUA' || fail "steer JSON"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/steer.jsonl") do r[#r + 1] = json.decode(l) end
local g0, hp0, zero, v0, s137, gs, cs, back, g1, hp1, v1, _, _, v2, s10, curve, v3, rear = table.unpack(r)
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
-- deep comparison of two records' numbers
local function same(a, b, tol, path)
  if type(a) == "table" then
    for k, x in pairs(a) do same(x, b[k], tol, path .. "." .. tostring(k)) end
  elseif type(a) == "number" then near(b, a, tol, path)
  else assert(a == b, path .. ": " .. tostring(a) .. " ~= " .. tostring(b)) end
end
-- steer 0 changes nothing: no undo step, the rack at 0
assert(zero.changed == "nothing (a rack move of 0 mm)" and zero.rack_mm == 0 and v0.undo == 0)
-- steer +13.7: the record
assert(s137.changed == "steer front +13.7 mm" and s137.rack_mm == 13.7 and s137.move_mm == 13.7)
assert(s137.corners.FL and s137.corners.FR and s137.angle_left_deg < 0, "a rack move to the left turns this axle right")
-- geometry in the steered position: the toe is the steer angle (design toe 0), the position said
assert(gs.position == "steered: front rack +13.7 mm", gs.position)
near(gs.corners.FL.toe_deg, -s137.angle_left_deg, 1e-9, "steered FL toe = -(left steer angle)")
assert(gs.axles.front.rack_mm == 13.7 and math.abs(gs.axles.front.roll_centre_lateral_mm) > 1)
-- corner works in the steered position, both solvers agreeing
assert(cs.converged == true and math.abs(cs.difference.roll_deg) < 1e-6)
assert(math.abs(cs.roll_deg - 3.0526) > 0.01, "the steered vehicle rolls otherwise")
-- steer -13.7 comes back to the design position: every hardpoint and figure to 1e-9 mm
assert(back.rack_mm == 0)
same(hp0, hp1, 1e-9, "hardpoints"); same(g0, g1, 1e-9, "geometry")
assert(v1.undo == 2, "two undo steps")
assert(v2.undo == 0, "undo twice takes both back")
-- steer 10 front: the figures, checked against the definitions
near(s10.angle_left_deg, -4.3745, 5e-5, "left road-wheel angle at rack +10 mm")
near(s10.angle_right_deg, -4.4470, 5e-5, "right road-wheel angle at rack +10 mm")
near(s10.inner_deg, 4.4470, 5e-5, "inner (right) wheel"); near(s10.outer_deg, 4.3745, 5e-5, "outer wheel")
near(s10.ackermann_pct, 38.528, 5e-4, "Ackermann 38.53 %")
do -- 100 (d_i - d_o) / (d_i - d_oA), cot d_oA = cot d_i + t / L (t 1540 mm, L 2700 mm)
  local di, d_o = math.rad(s10.inner_deg), math.rad(s10.outer_deg)
  local doA = math.atan(1 / (1 / math.tan(di) + 1540 / 2700))
  near(s10.ackermann_pct, 100 * (di - d_o) / (di - doA), 1e-6, "Ackermann from its definition")
end
near(s10.steer_ratio_deg_per_mm, -0.4422, 5e-5, "steer ratio at rack +10 mm")
near(s10.steer_ratio_deg_per_mm, (s10.ratio_left_deg_per_mm + s10.ratio_right_deg_per_mm) / 2, 1e-12, "the mean ratio")
-- the curve: rows every 0.5 mm, the ratio the slope of the angles, mirror symmetry, Ackermann null straight ahead
assert(curve.chart == "steer" and #curve.rows == 81 and curve.stopped == false)
local function at(x) for _, row in ipairs(curve.rows) do if row.rack_mm == x then return row end end end
local m, p = at(9.5), at(10.5)
near(at(10).ratio_left_deg_per_mm, p.angle_left_deg - m.angle_left_deg, 1e-4, "left steer ratio = slope of the curve")
near(at(10).ratio_right_deg_per_mm, p.angle_right_deg - m.angle_right_deg, 1e-4, "right steer ratio = slope")
near(at(10).angle_left_deg, s10.angle_left_deg, 1e-9, "the curve at +10 as steer 10")
near(at(-15).angle_left_deg, -at(15).angle_right_deg, 1e-9, "steering left mirrors steering right")
assert(at(0).ackermann_pct == json.null and at(0).angle_left_deg == 0, "Ackermann is not defined straight ahead")
near(at(20).ackermann_pct, 40.4719, 5e-4, "Ackermann at rack +20 mm")
-- the curve leaves the model alone: the rack stays at +10 (one undo step)
assert(v3.undo == 1)
-- the rear axle steers too (the multi-link's toe link)
assert(rear.axle == "rear" and rear.rack_mm == 5 and rear.angle_left_deg < 0)
LUA
# the table within 80 columns
expect_exit 0 $KS -v $V -e 'steer 10' -e 'steer curve -20 20 10'
expect_out_match '^Ackermann +38\.5280 +%$'
expect_out_match '^steer ratio \(mean\) +-0\.4422 +deg/mm$'
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "steer: a line wider than 80 columns"
# undo in a session: the rack back at 0, geometry as designed
expect_exit 0 $KS -v $V -e 'steer 10' -e 'undo' -e 'geometry FL'
expect_out_match '^position +design position$'
# a steered model saves its rack and loads back to the same steered geometry
expect_exit 0 $KS -v $V --json -e 'steer 10' -e 'geometry' -e 'save build/tests/out/steer_saved.lua'
head -2 /tmp/ks_out.$$ | tail -1 > build/tests/out/steer_saved.json
grep -q 'rack = 10,' build/tests/out/steer_saved.lua || fail "save does not write the rack"
expect_exit 0 $KS -v build/tests/out/steer_saved.lua --json -e 'geometry'
cmp -s /tmp/ks_out.$$ build/tests/out/steer_saved.json || fail "the saved steered model's geometry differs"
# bad words
expect_exit 1 $KS -v $V -e 'steer x'
expect_err_match "steer: RACK_MM \(mm\) must be a finite number, not 'x'"
expect_exit 1 $KS -v $V -e 'steer 5 axle=middle'
expect_err_match "unknown axle 'middle' \(accepted: front, rear\)"
finish
