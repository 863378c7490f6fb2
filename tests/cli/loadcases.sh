# brake, accel and corner AY ax=AX: the steady load cases of the paper's
# vehicle (lateral forces through the links, bias 0.6, springs on the
# carrier), with the weight (gravity=on), from the command line, from Lua
# and in the table; bad options refused, the model unchanged.
. tests/lib.sh
expect_exit 0 $KS -v $V --json -e 'brake 5 model=linkage' -e 'brake 5 model=linkage brakes=inboard check' \
  -e 'accel 3 model=linkage' -e 'corner 3 ax=-4 model=linkage check' -e 'corner 3 gravity=on' \
  -e 'corner 3 gravity=on model=linkage' -e 'brake 5 gravity=on model=linkage' \
  -e 'brake 5 model=linkage bias=0.7' -e 'accel 3 model=linkage drive=all' -e 'accel 3 model=linkage drive=0.25'
out > build/tests/out/loadcases.jsonl
ks_lua <<'LUA' || fail "the load cases' JSON does not hold the figures"
local r = dofile("tests/rows.lua").lines("build/tests/out/loadcases.jsonl")
assert(#r == 10, "ten JSON lines, got " .. #r)
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6g, want %.6g", what, a, b)) end
local function case(x, ax, roll, pitch, heave, s, what)
  assert(x.converged == true and x.ax == ax, what .. ": converged at AX " .. ax)
  near(x.roll_deg, roll, 6e-5, what .. " roll"); near(x.pitch_deg, pitch, 6e-5, what .. " pitch")
  near(x.heave_mm, heave, 6e-4, what .. " heave")
  if s then
    for k, c in ipairs({ "FL", "FR", "RL", "RR" }) do near(x.springs[c].force_N, s[k], 1e-2, what .. " spring " .. c) end
  end
end
case(r[1], -5, 0, 1.0730, -6.471, { 831.53, 831.53, -464.78, -464.78 }, "brake 5 outboard")
case(r[2], -5, 0, 1.3301, -3.246, { 907.36, 907.36, -692.88, -692.88 }, "brake 5 inboard")
assert(r[2].load.brakes.front == "inboard" and r[2].load.tyres.FL.at == "W", "inboard brakes act at W")
assert(math.abs(r[2].difference.pitch_deg) < 1e-4 and math.abs(r[2].difference.heave_mm) < 1e-3, "solvers agree")
case(r[3], 3, 0, -0.6681, 7.202, { -591.64, -591.64, 213.73, 213.73 }, "accel 3 rear drive")
assert(r[3].load.tyres.FL.fx_N == 0 and r[3].load.tyres.RL.fx_N == 1500, "rear drive: 3000 N on the rear axle")
case(r[4], -4, 2.6395, 0.8839, -4.803, { -248.65, 1608.89, -1256.71, 484.19 }, "corner 3 ax=-4")
assert(r[4].ay == 3 and math.abs(r[4].difference.roll_deg) < 1e-4, "combined: solvers agree")
case(r[5], 0, 3.4060, -0.0010, 1.600, nil, "corner 3 gravity paper")
assert(r[5].load.gravity == true, "gravity said")
near(r[5].springs.FL.static_N, 2829.71, 6e-3, "front preload"); near(r[5].springs.RR.static_N, 2937.32, 6e-3, "rear preload")
case(r[6], 0, 3.1146, 0.0158, 0.758, { -1075.15, 1083.85, -1056.29, 1026.40 }, "corner 3 gravity linkage")
case(r[7], -5, 0, 1.0439, -6.317, { 809.32, 809.32, -451.79, -451.79 }, "brake 5 gravity")
assert(r[1].load.gravity == false and r[1].springs.FL.static_N == nil, "no gravity: no preload")
-- the bias moves the braking force forward: 3500 N on the front axle
assert(r[8].load.brake_bias == 0.7 and r[8].load.tyres.FL.fx_N == -1750, "bias 0.7")
assert(r[9].load.drive_front == 0.5 and r[9].load.tyres.FL.fx_N == 750, "all-wheel drive: half each")
assert(r[10].load.drive_front == 0.25 and r[10].load.tyres.RR.fx_N == 1125, "drive=0.25: a quarter at the front")
LUA
# from Lua: the commands are the API's functions
$KS -v $V -s /dev/stdin <<'LUA' || fail "brake and accel from Lua"
local b = kinestat.brake(5, { model = "linkage" })
assert(math.abs(b.pitch_deg - 1.0730) < 6e-5, "brake from Lua: " .. b.pitch_deg)
local a = kinestat.accel(3, { model = "linkage", drive = "rear" })
assert(math.abs(a.heave_mm - 7.202) < 6e-4, "accel from Lua: " .. a.heave_mm)
local c = kinestat.corner(3, { ax = -4, model = "linkage" })
assert(math.abs(c.roll_deg - 2.6395) < 6e-5, "combined from Lua")
LUA
# the table: pitch > 0 nose down, the load case said
expect_exit 0 $KS -v $V -e 'brake 5 model=linkage'
expect_out_match '^pitch +1\.0730 +deg'
expect_out_match '^longitudinal acceleration AX.* -5\.0000 +m/s\^2'
expect_out_match 'brake bias \(front share\) +0\.6000'
# bad input: said, exit 1
expect_refused "^kinestat: brake: DECEL \(m/s\^2\) must be from 0 to 100, not '-1'" -e 'brake -1'
expect_refused "^kinestat: brake: DECEL \(m/s\^2\) must be a finite number" -e 'brake nan'
expect_refused "^kinestat: accel: AX \(m/s\^2\) must be from 0 to 100, not '-2'" -e 'accel -2'
expect_refused "^kinestat: brake: bias must be" -e 'brake 5 bias=1.5'
expect_refused "^kinestat: accel: drive must be" -e 'accel 3 drive=2'
expect_refused "^kinestat: accel: drive must be rear, front, all or a .*number.*, not 'middle'" -e 'accel 3 drive=middle'
expect_refused "^kinestat: corner: unknown brakes 'disc'" -e 'corner 3 ax=-2 brakes=disc'
expect_refused "^kinestat: corner: unknown gravity 'yes'" -e 'corner 3 gravity=yes'
expect_refused "^kinestat: corner: ax must be a finite number" -e 'corner 3 ax=inf'
# a failed load case leaves the last result as it was
$KS -v $V -s /dev/stdin <<'LUA' || fail "a refused accel changed the last result"
kinestat.brake(5, { model = "linkage" })
assert(not pcall(kinestat.accel, -1), "accel -1 is refused")
assert(not pcall(kinestat.corner, 3, { bias = 2 }), "bias 2 is refused")
local r = kinestat.show("result")
assert(r.ax == -5 and math.abs(r.pitch_deg - 1.0730) < 6e-5, "the brake's result stays")
LUA
# the vehicle file's setup is the default of every load case; an option overrides it
scratch loadcases
sed 's/^  cg   = {0, 0, 900},.*/  cg = {0, 0, 900}, brake_bias = 0.7, drive = "all", drive_front = 0.3, gravity = true,\n  brakes = { front = "inboard" },/' \
  $V > "$T/car.lua"
$KS -v "$T/car.lua" -s /dev/stdin <<'LUA' || fail "the vehicle's load setup is not the load cases' default"
local b = kinestat.brake(5, { model = "linkage" })
assert(b.load.brake_bias == 0.7 and b.load.gravity == true, "bias and gravity from the file")
assert(b.load.brakes.front == "inboard" and b.load.brakes.rear == "outboard", "brakes from the file")
assert(b.load.tyres.FL.fx_N == -1750 and b.load.tyres.FL.at == "W" and b.load.tyres.RL.at == "P", "inboard front only")
assert(math.abs(b.springs.FL.static_N - 2829.71) < 6e-3, "gravity's preload")
local a = kinestat.accel(2, { model = "linkage" })
assert(a.load.drive_front == 0.3 and a.load.tyres.FL.fx_N == 300, "drive all, 30 % front, from the file")
local o = kinestat.brake(5, { model = "linkage", bias = 0.6, brakes = "outboard", gravity = "off" })
assert(math.abs(o.pitch_deg - 1.0730) < 6e-5 and o.load.gravity == false, "the options override the file")
LUA
finish
