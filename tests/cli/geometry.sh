# geometry: the wheel geometry of the position at rest through the command:
# the figures of the paper's front-left one by one, the strut on the lower arm
# (spring on the arm), the rates against the slope of travel, a symmetric
# vehicle, the defaults and the virtual kingpin said
. tests/lib.sh
expect_exit 0 $KS -v $V --json -e 'geometry' -e 'geometry FL' -e 'geometry rear'
out > build/tests/out/geometry.jsonl
ks_lua <<'LUA' || fail "geometry JSON"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/geometry.jsonl") do r[#r + 1] = json.decode(l) end
local g, fl_only, rear = r[1], r[2], r[3]
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
local FL = g.corners.FL
-- wheel geometry, paper front-left (wheel_center {1360, 770, 300}, spindle {1360, 670, 300}): one check per quantity
near(FL.camber_deg, 0, 1e-12, "camber 0 deg")
near(FL.toe_deg, 0, 1e-12, "toe 0 deg")
near(FL.caster_deg, 3.4807, 5e-5, "caster 3.4807 deg")
near(FL.kpi_deg, 8.4672, 5e-5, "kingpin inclination 8.4672 deg")
near(FL.scrub_mm, 3.229, 5e-4, "scrub radius 3.229 mm")
near(FL.trail_mm, 11.787, 5e-4, "mechanical trail 11.787 mm")
near(FL.kingpin_offset_mm, 47.889, 5e-4, "kingpin offset at the wheel centre 47.889 mm")
near(g.axles.front.roll_centre_height_mm, 50.16, 5e-3, "front roll-centre height 50.16 mm")
-- the paper example's motion ratio and K, the strut on the carrier (the file's spring_on)
near(FL.motion_ratio, 0.8600, 5e-5, "motion ratio 0.8600"); near(FL.K_N_per_mm, 22.187, 5e-4, "K 22.187 N/mm")
assert(FL.spring_on == "carrier")
-- the rest of the wheel geometry: the spin axis, instant centres and swing arms, rates, track, the roll axis
near(FL.spin_axis[2], 1, 1e-12, "spin axis +Y"); near(g.corners.FR.spin_axis[2], -1, 1e-12, "FR spin axis -Y")
near(FL.contact_point[3], 0, 1e-9, "P on the ground")
assert(type(FL.camber_gain_deg_per_mm) == "number" and type(FL.bump_steer_deg_per_mm) == "number")
near(FL.camber_gain_deg_per_mm, -180 / math.pi / FL.fvsa_mm, 2e-5, "camber gain = -1/FVSA (camber 0)")
assert(#FL.front_view_ic == 3 and #FL.side_view_ic == 3 and type(FL.svsa_mm) == "number")
near(g.axles.front.track_mm, 1540, 1e-9, "front track 1540 mm"); near(g.axles.rear.track_mm, 1520, 1e-9, "rear track")
assert(type(g.axles.front.roll_centre_migration_mm_per_mm) == "number")
near(g.roll_axis.point[3], g.axles.front.roll_centre_height_mm, 1e-9, "the roll axis through the front roll centre")
local dz = g.axles.front.roll_centre_height_mm - g.axles.rear.roll_centre_height_mm
near(math.tan(g.roll_axis.inclination_deg * math.pi / 180), dz / 2700, 1e-9, "the roll axis through the rear roll centre")
-- a symmetric vehicle: roll centres on y = 0, the right figures the left's
for _, ax in ipairs({ "front", "rear" }) do
  near(g.axles[ax].roll_centre[2], 0, 1e-9, ax .. " roll centre on y = 0")
end
for _, p in ipairs({ { "FL", "FR" }, { "RL", "RR" } }) do
  for k, v in pairs(g.corners[p[1]]) do
    -- (a screw's pitch changes its sign in a mirror)
    local want = k == "kingpin_pitch_mm_per_rad" and -v or v
    if type(v) == "number" then near(g.corners[p[2]][k], want, 1e-9, p[2] .. "." .. k .. " as " .. p[1]) end
  end
end
-- the multi-link's kingpin is virtual, and the record says where it comes from
assert(FL.kingpin == "N8-N4" and g.corners.RL.kingpin == "instant axis", g.corners.RL.kingpin)
assert(g.notes.virtual_kingpin:find("^RL, RR: a multi%-link without ball joints: the kingpin is the carrier's instant axis"),
  g.notes.virtual_kingpin)
assert(g.notes.virtual_kingpin:find("toe link N8%-N9"))
assert(g.notes.defaults == nil, "the paper's file gives every wheel")
assert(FL.wheel_center_given == true and FL.spindle_given == true)
-- what a dashboard panel needs, for one corner and for an axle
assert(fl_only.corners.FL and not fl_only.corners.FR and fl_only.axles.front and not fl_only.axles.rear and not fl_only.roll_axis)
for _, k in ipairs({ "camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_mm" }) do
  assert(fl_only.corners.FL[k] == FL[k], k)
end
assert(rear.corners.RL and rear.corners.RR and not rear.corners.FL and rear.axles.rear.roll_centre_height_mm)
assert(g.position == "design position")
LUA
# the table: the figures, the signs, within 80 columns
expect_exit 0 $KS -v $V -e 'geometry'
expect_out_match '^  caster \(deg\) +3\.4807 +3\.4807 +1\.0408 +1\.0408$'
expect_out_match '^  kingpin inclination \(deg\) +8\.4672 +8\.4672 +8\.6556 +8\.6556$'
expect_out_match '^  roll centre height +50\.1608 +92\.1647 +mm$'
expect_out_match '^signs +ISO 8855 axes'
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "geometry: a line wider than 80 columns"

# spring on the arm: the strut on the lower arm (0.6775 / 13.771) against the carrier (0.8600 / 22.187), and the roll each gives
sed 's/spring_on = "carrier"/spring_on = "lower_arm"/' $V > build/tests/out/geometry_arm.lua
expect_exit 0 $KS -v build/tests/out/geometry_arm.lua --json -e 'geometry FL' -e 'corner 3.0' -e 'corner 3.0 model=linkage check'
out > build/tests/out/geometry_arm.jsonl
expect_exit 0 $KS -v $V --json -e 'corner 3.0' -e 'corner 3.0 model=linkage'
out >> build/tests/out/geometry_arm.jsonl
ks_lua <<'LUA' || fail "spring on the arm through geometry and corner"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/geometry_arm.jsonl") do r[#r + 1] = json.decode(l) end
local function near(got, want, tol, what) assert(math.abs(got - want) <= tol, string.format("%s = %.6g, want %.6g", what, got, want)) end
local arm, arm_c, arm_l, car_c, car_l = r[1].corners.FL, r[2], r[3], r[4], r[5]
assert(arm.spring_on == "lower_arm")
near(arm.motion_ratio, 0.6775, 5e-5, "motion ratio on the lower arm 0.6775"); near(arm.K_N_per_mm, 13.771, 5e-4, "K on the lower arm 13.771")
near(arm.camber_gain_deg_per_mm, -0.0115353, 1e-6, "the spring's mount moves no wheel")
near(arm_c.roll_deg, 3.8138, 5e-4, "roll at 3 m/s^2, strut on the lower arm, model paper")
near(arm_l.roll_deg, 3.4760, 5e-4, "roll, strut on the lower arm, model linkage")
assert(math.abs(arm_l.difference.roll_deg) < 1e-6, "both solvers honour the lower arm")
near(car_c.roll_deg, 3.0526, 5e-4, "roll, strut on the carrier, model paper")
near(car_l.roll_deg, 2.7950, 5e-4, "roll, strut on the carrier, model linkage")
LUA
# opt honours it too: the arm's K before the search is 13.77
expect_exit 0 $KS -v build/tests/out/geometry_arm.lua --json -e 'opt strut front'
grep -Eq '"K_before":13\.771[0-9]*,"K_after"' /tmp/ks_out.$$ || fail "opt does not start from the arm's K 13.77: $(head -c 300 /tmp/ks_out.$$)"

# the defaults: a file without wheel_center and spindle, and a tyre radius of its own on the rear
sed -e '/wheel_center = {1360/d' -e 's/    wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300},.*/    tyre_radius = 320,/' \
  $V > build/tests/out/geometry_defaults.lua
expect_exit 0 $KS -v build/tests/out/geometry_defaults.lua --json -e 'geometry'
out > build/tests/out/geometry_defaults.jsonl
ks_lua <<'LUA' || fail "geometry says when a corner takes the defaults"
local json = dofile("tests/json.lua")
local g = json.decode(io.open("build/tests/out/geometry_defaults.jsonl"):read("l"))
assert(g.corners.FL.wheel_center_given == false and g.corners.FL.spindle_given == false)
assert(g.corners.RL.tyre_radius_mm == 320 and g.corners.RL.wheel_center[3] == 320 and g.corners.FL.tyre_radius_mm == 300)
assert(g.notes.defaults:find("FL, FR: no wheel_center: the wheel centre W is the contact point raised by the tyre radius " ..
  "%(300 mm, the default: no tyre_radius given%); no spindle: the spin axis is along Y", 1), g.notes.defaults)
assert(g.notes.defaults:find("RL, RR: no wheel_center: .*%(320 mm, the corner's tyre_radius%)"), g.notes.defaults)
-- wheel geometry: the defaults leave the kingpin, scrub and the roll centre as they were
assert(math.abs(g.corners.FL.scrub_mm - 3.229) < 5e-4 and math.abs(g.axles.front.roll_centre_height_mm - 50.16) < 5e-3)
LUA

# rates from S_H against the slope of travel over +-0.5 mm (1e-4 deg/mm), through the commands
ks_lua <<'LUA' || fail "rates against finite travel"
local v = kinestat.load("vehicles/zhou2020.lua")
local g = v:geometry()
for _, c in ipairs({ "FL", "RR" }) do
  local t = v:travel(c, -0.5, 0.5, 1).rows
  local gc = g.corners[c]
  assert(math.abs(gc.camber_gain_deg_per_mm - (t[2].camber_deg - t[1].camber_deg)) < 1e-4, c .. " camber gain")
  assert(math.abs(gc.bump_steer_deg_per_mm - (t[2].toe_deg - t[1].toe_deg)) < 1e-4, c .. " bump steer")
  local ax = g.axles[c == "FL" and "front" or "rear"]
  assert(math.abs(ax.roll_centre_migration_mm_per_mm - (t[2].roll_centre_height_mm - t[1].roll_centre_height_mm)) < 1e-4,
    c .. " roll-centre migration")
end
LUA
finish
