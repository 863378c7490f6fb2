# anti: the anti-features and the rest of a K&C sheet through the commands:
# geometry's per-corner side-view slopes and per-axle anti-percentages of
# the paper's vehicle (bias 0.6, outboard brakes, rear drive) to their
# printed digits, null for the axle that is not driven; the same with the
# CG half as high (every anti-percentage doubles); roll camber and roll
# steer against travel's exact closures in roll (the slope of toe and camber
# against the body's roll); travel rows, sens, explain anti and compliance's
# longitudinal and aligning loads; a vehicle file's bias, drive, brakes and
# gravity (the preload's share of the wheel rate); the tables within 80
# columns.
. tests/lib.sh
scratch anti
sed 's/cg   = {0, 0, 900}/cg   = {0, 0, 450}/' $V > "$T/low.lua"
grep -q 'cg   = {0, 0, 450}' "$T/low.lua" || fail "the scratch vehicle's CG was not lowered"
expect_exit 0 $KS -v $V --json -e 'geometry' -e 'load '"$T/low.lua" -e 'geometry' -e 'geometry RL'
out > "$T/geo.jsonl"
T="$T" ks_lua <<'LUA' || fail "geometry's anti-features"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/geo.jsonl") do r[#r + 1] = json.decode(l) end
local g, low, rl = r[1], r[3], r[4]
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
-- the side-view slopes (+ the point moves forward as the wheel rises), the right the left's mirror
near(g.corners.FL.side_view_slope_P, 0.05397, 5e-6, "FL tan(theta_P)")
near(g.corners.FL.side_view_slope_W, 0.00290, 5e-6, "FL tan(theta_W)")
near(g.corners.RL.side_view_slope_P, -0.39816, 5e-6, "RL tan(theta_P)")
near(g.corners.RL.side_view_slope_W, -0.22181, 5e-6, "RL tan(theta_W)")
near(g.corners.RR.side_view_slope_P, -0.39816, 5e-6, "RR tan(theta_P)")
-- anti-dive 9.714 %, rear anti-lift 47.779 %, rear anti-squat 66.544 %, the front not driven
near(g.axles.front.anti_braking_pct, 9.714, 5e-4, "anti-dive")
near(g.axles.rear.anti_braking_pct, 47.779, 5e-4, "rear anti-lift")
near(g.axles.rear.anti_traction_pct, 66.544, 5e-4, "rear anti-squat")
assert(g.axles.front.anti_traction_pct == json.null, "the front is not driven: null")
near(g.axles.front.brake_share, 0.6, 1e-15, "front brake share"); near(g.axles.rear.drive_share, 1, 0, "rear drive share")
-- the load setup it says it used
local ls = g.load_setup
near(ls.wheelbase_mm, 2700, 1e-9, "L"); near(ls.cg_height_mm, 900, 1e-9, "h"); near(ls.brake_bias, 0.6, 0, "bias")
assert(ls.drive == "rear" and ls.brakes_front == "outboard" and ls.brakes_rear == "outboard", "the defaults")
assert(g.signs_kc:find("tan%(theta%) = v_x / v_z") and g.signs_kc:find("%+ resists the pitch"), g.signs_kc)
-- the CG half as high: every percentage doubles, the slopes stay
near(low.axles.front.anti_braking_pct, 2 * 9.71425, 2e-4, "anti-dive, h 450")
near(low.axles.rear.anti_braking_pct, 2 * g.axles.rear.anti_braking_pct, 1e-9, "anti-lift, h 450")
near(low.axles.rear.anti_traction_pct, 2 * g.axles.rear.anti_traction_pct, 1e-9, "anti-squat, h 450")
near(low.corners.FL.side_view_slope_P, g.corners.FL.side_view_slope_P, 0, "slopes do not depend on the CG")
near(low.load_setup.cg_height_mm, 450, 0, "h 450")
-- one axle: its corners and its anti-features
assert(rl.corners.RL and not rl.corners.FL and rl.axles.rear.anti_braking_pct and not rl.axles.front, "geometry RL")
-- the ride: rate = K (rigid tyres), sprung mass by the lever rule (CG at x 0: 1340/2700 of 1000 kg on the front)
near(g.corners.FL.ride_rate_N_per_mm, g.corners.FL.K_N_per_mm, 0, "ride rate, rigid tyre")
near(g.corners.FL.sprung_mass_kg, 500 * 1340 / 2700, 1e-9, "FL sprung mass")
near(g.corners.RL.sprung_mass_kg, 500 * 1360 / 2700, 1e-9, "RL sprung mass")
near(g.corners.FL.ride_frequency_Hz, math.sqrt(1000 * g.corners.FL.K_N_per_mm / (500 * 1340 / 2700)) / (2 * math.pi), 1e-9,
  "FL ride frequency")
local heave, pitch = 0, 0
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  local k, x = g.corners[c].ride_rate_N_per_mm, g.corners[c].contact_point[1]
  heave = heave + k; pitch = pitch + k * x * x
end
near(g.ride.heave_rate_N_per_mm, heave, 1e-9, "heave rate")
near(g.ride.pitch_rate_Nm_per_deg, pitch / 1000 * math.pi / 180, 1e-6, "pitch rate about the CG")
-- the wheelbase grows as a front wheel rises (W forward), and as a rear one does (W rearward)
near(g.corners.FL.wheelbase_change_mm_per_mm, 0.00290, 5e-6, "FL wheelbase change")
near(g.corners.RL.wheelbase_change_mm_per_mm, 0.22181, 5e-6, "RL wheelbase change")
LUA

# roll camber and roll steer against travel in roll: the lead wheel's toe and
# camber against the body's roll (+ left side up) over +-0.5 mm of opposite
# travel, each corner closed exactly; per deg of roll towards the wheel
expect_exit 0 $KS -v $V --json -e 'travel FL -0.5 0.5 0.5 mode=roll' -e 'travel RR -0.5 0.5 0.5 mode=roll' -e 'geometry'
out > "$T/roll.jsonl"
T="$T" ks_lua <<'LUA' || fail "roll camber and roll steer against travel mode=roll"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/roll.jsonl") do r[#r + 1] = json.decode(l) end
local g = r[3]
for k, c in ipairs({ "FL", "RR" }) do
  local a, b = r[k].rows[1], r[k].rows[3]
  local towards = c == "FL" and -1 or 1 -- a roll towards FL lowers the left side
  local droll = towards * (b.body_roll_deg - a.body_roll_deg)
  local cam, toe = (b.camber_deg - a.camber_deg) / droll, (b.toe_deg - a.toe_deg) / droll
  assert(math.abs(cam - g.corners[c].roll_camber_deg_per_deg) < 1e-5, c .. " roll camber " .. cam .. " against " ..
    g.corners[c].roll_camber_deg_per_deg)
  assert(math.abs(toe - g.corners[c].roll_steer_deg_per_deg) < 1e-5, c .. " roll steer " .. toe .. " against " ..
    g.corners[c].roll_steer_deg_per_deg)
  -- the rows at rest carry the same figures
  assert(math.abs(r[k].rows[2].roll_camber_deg_per_deg - g.corners[c].roll_camber_deg_per_deg) < 1e-9, c .. " row")
end
-- the outer wheel of a left turn (FR) loses camber to the ground as the paper's front rolls: + top outboard
assert(g.corners.FR.roll_camber_deg_per_deg > 0.8 and g.corners.FR.roll_camber_deg_per_deg < 0.9, g.corners.FR.roll_camber_deg_per_deg)
-- the axle's roll steer: the mean steer angle, + left per deg of roll (left side up)
assert(math.abs(g.axles.front.roll_steer_deg_per_deg - 0.5 * (g.corners.FL.roll_steer_deg_per_deg + g.corners.FR.roll_steer_deg_per_deg)) < 1e-12)
LUA

# travel rows: the anti-percentages in every position, - for the undriven front
expect_exit 0 $KS -v $V --json -e 'travel FL -20 20 20' -e 'travel RL 0 0 1'
out > "$T/travel.jsonl"
T="$T" ks_lua <<'LUA' || fail "travel rows' anti-features"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/travel.jsonl") do r[#r + 1] = json.decode(l) end
local rest = r[1].rows[2]
assert(math.abs(rest.anti_braking_pct - 9.714) < 5e-4 and rest.anti_traction_pct == json.null, "FL at rest")
assert(math.abs(rest.side_view_slope_P - 0.05397) < 5e-6 and math.abs(rest.side_view_slope_W - 0.00290) < 5e-6, "FL slopes at rest")
assert(r[1].rows[1].anti_braking_pct > rest.anti_braking_pct and r[1].rows[3].anti_braking_pct < rest.anti_braking_pct,
  "anti-dive falls as the front wheel rises")
local rl = r[2].rows[1]
assert(math.abs(rl.anti_braking_pct - 47.779) < 5e-4 and math.abs(rl.anti_traction_pct - 66.544) < 5e-4, "RL at rest")
LUA
expect_exit 0 $KS -v $V -e 'travel FL 0 0 1'
expect_out_match '^ +0\.0000 +0\.0029 +9\.7142 +unknown$'

# the table: the figures, within 80 columns
expect_exit 0 $KS -v $V -e 'geometry'
# (a label wider than its column puts the figures on the next line)
label_then() { grep -A1 -- "$1" /tmp/ks_out.$$ | tail -n 1 | grep -Eq -- "$2" || fail "geometry: $1: $(grep -A1 -- "$1" /tmp/ks_out.$$)"; }
label_then '^  side-view slope at P (+ forward in bump)$' '^ +0\.0540 +0\.0540 +-0\.3982 +-0\.3982$'
label_then '^  anti, braking: dive (front), lift (rear)$' '^ +9\.7142 +47\.7789  %$'
label_then '^  anti, traction: lift (front), squat (rear)$' '^ +not driven +66\.5440  %$'
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "geometry: a line wider than 80 columns"

# sens: the quantities and their units
expect_exit 0 $KS -v $V -e 'sens anti_braking_front top=2' -e 'sens roll_camber_FR top=1' -e 'sens ride_frequency_FL top=1'
unwrap /tmp/ks_out.$$ > "$T/sens.txt"
grep -Eq '^its value now +9\.7142  %$' "$T/sens.txt" || fail "sens anti_braking_front: $(head -5 "$T/sens.txt")"
grep -Eq '^derivative unit +% per mm$' "$T/sens.txt" || fail "sens anti_braking_front's unit"
grep -Eq '^derivative unit +deg/deg per mm$' "$T/sens.txt" || fail "sens roll_camber_FR's unit"
grep -Eq '^derivative unit +Hz/mm$' "$T/sens.txt" || fail "sens ride_frequency_FL's unit"
expect_exit 0 $KS -v $V --json -e 'mc 4 quantities=anti_braking_rear,anti_traction_front,roll_steer_RL seed=1 threads=1'
grep -q '"anti_traction_front":{"unit":"%","mean":0,' /tmp/ks_out.$$ || fail "mc: anti_traction_front is not 0 (not driven): $(head -c 300 /tmp/ks_out.$$)"

# explain anti: from S_H to the percentages, the live numbers
expect_exit 0 $KS -v $V -e 'explain anti'
tr '\n' ' ' < /tmp/ks_out.$$ | tr -s ' ' > "$T/explain.txt"
grep -q 'FL: tan(theta_P) = 0\.05397, tan(theta_W) = 0\.00290; RL: tan(theta_P) = -0\.39816, tan(theta_W) = -0\.22181' "$T/explain.txt" ||
  fail "explain anti: the slopes: $(grep tan "$T/explain.txt" | head -3)"
grep -q 'anti-dive 9\.714 % (at P), rear anti-lift 47\.779 % (at P); front anti-lift: not driven, rear anti-squat 66\.544 %' "$T/explain.txt" ||
  fail "explain anti: the percentages"
grep -q '1000 x 0\.05397 / 0\.8600 = 62\.75 N' "$T/explain.txt" || fail "explain anti: the spring's check"
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "explain anti: a line wider than 80 columns"

# the vehicle file's load setup: bias 0.7, all-wheel drive 30 % front, inboard
# front brakes, gravity on.  The front brakes at W: anti-dive 100 x 0.00290 x 3
# x 0.7 = 0.609 %; rear anti-lift 100 x 0.39816 x 3 x 0.3 = 35.834 %; front
# anti-lift 100 x 0.00290 x 3 x 0.3 = 0.261 %, rear anti-squat 100 x 0.22181 x
# 3 x 0.7 = 46.581 %; the springs' preload F0 2829.71 N front, 2937.32 N rear
awk '{ print } /^  mass = 1000,/ { print "  brake_bias = 0.7, drive = \"all\", drive_front = 0.3,\n  brakes = { front = \"inboard\" }, gravity = true," }' \
  $V > "$T/setup.lua"
expect_exit 0 $KS -v "$T/setup.lua" --json -e 'geometry'
out > "$T/setup.json"
T="$T" ks_lua <<'LUA' || fail "the vehicle file's bias, drive, brakes and gravity in geometry"
local json = dofile("tests/json.lua")
local f = assert(io.open(os.getenv("T") .. "/setup.json")); local g = json.decode(f:read("a")); f:close()
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
local fr, re, FL, RL = g.axles.front, g.axles.rear, g.corners.FL, g.corners.RL
near(fr.anti_braking_pct, 0.609, 5e-4, "anti-dive, inboard front brakes (at W), bias 0.7")
near(fr.anti_braking_pct, 100 * FL.side_view_slope_W * 3 * 0.7, 1e-9, "anti-dive from W's slope")
near(re.anti_braking_pct, 35.834, 5e-4, "rear anti-lift, 0.3 of the braking at P")
near(fr.anti_traction_pct, 0.261, 5e-4, "front anti-lift, 0.3 of the traction")
near(re.anti_traction_pct, 46.581, 5e-4, "rear anti-squat, 0.7 of the traction")
near(fr.brake_share, 0.7, 1e-15, "front brake share"); near(re.drive_share, 0.7, 1e-15, "rear drive share")
assert(g.load_setup.drive == "all" and g.load_setup.brakes_front == "inboard" and g.load_setup.brakes_rear == "outboard")
near(g.load_setup.brake_bias, 0.7, 0, "bias"); near(g.load_setup.drive_front, 0.3, 0, "drive_front")
-- gravity: the preloads, their share of the wheel rate, which the ride takes
near(FL.static_spring_N, 2829.71, 5e-3, "F0 front"); near(RL.static_spring_N, 2937.32, 5e-3, "F0 rear")
assert(FL.preload_rate_N_per_mm > 1 and FL.preload_rate_N_per_mm < 1.3, "FL's preload share " .. FL.preload_rate_N_per_mm)
near(FL.wheel_rate_N_per_mm, FL.K_N_per_mm + FL.preload_rate_N_per_mm, 1e-12, "the wheel rate with the preload")
near(FL.ride_rate_N_per_mm, FL.wheel_rate_N_per_mm, 0, "the ride rate (rigid tyres)")
near(FL.ride_frequency_Hz, math.sqrt(1000 * FL.wheel_rate_N_per_mm / FL.sprung_mass_kg) / (2 * math.pi), 1e-12, "frequency")
LUA
expect_exit 0 $KS -v "$T/setup.lua" -e 'explain anti'
tr '\n' ' ' < /tmp/ks_out.$$ | tr -s ' ' > "$T/explain2.txt"
grep -q 'anti-dive 0\.609 % (at W), rear anti-lift 35\.834 % (at P); front anti-lift 0\.261 %, rear anti-squat 46\.581 %' \
  "$T/explain2.txt" || fail "explain anti with the file's setup: $(grep -o 'anti-dive [^;]*;[^(]*' "$T/explain2.txt")"
expect_exit 0 $KS -v "$T/setup.lua" -e 'sens anti_traction_front top=1'
expect_out_match '^its value now +0\.2610  %$'

# compliance: the longitudinal force at P and at W and the aligning moment
expect_exit 0 $KS -v $V --json -e 'set front.bushing 5000' -e 'compliance FL'
out | sed -n 2p > "$T/cmpl.json"
T="$T" ks_lua <<'LUA' || fail "compliance's longitudinal and aligning loads"
local json = dofile("tests/json.lua")
local f = assert(io.open(os.getenv("T") .. "/cmpl.json")); local c = json.decode(f:read("a")); f:close()
local p, w, m = c.longitudinal_at_P.FL, c.longitudinal_at_W.FL, c.aligning.FL
assert(math.abs(c.corners.FL.toe_deg_per_kN - 0.0886) < 5e-5, "the lateral case stands")
-- braking pulls the contact point rearward (+ rearward) and, at P, down: the front's anti-dive slope
assert(p.longitudinal_mm_per_kN > 0 and p.longitudinal_mm_per_kN == -p.contact_motion_mm_per_kN[1], "at P, rearward")
assert(p.contact_motion_mm_per_kN[3] < 0, "at P the wheel droops (anti-dive)")
assert(w.longitudinal_mm_per_kN > 0 and w.longitudinal_mm_per_kN < p.longitudinal_mm_per_kN, "at W, less")
assert(type(m.toe_deg_per_kNm) == "number" and m.toe_deg_per_kNm < 0, "the aligning moment turns the front outboard: toe-out")
assert(#m.contact_motion_mm_per_kNm == 3)
LUA
expect_exit 0 $KS -v $V -e 'set front.bushing 5000' -e 'compliance front'
expect_out_match '^braking force at P, per kN +FL +FR$'
expect_out_match '^aligning moment, per kN m +FL +FR$'
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "compliance: a line wider than 80 columns"
finish
