# forces: the link, spring and joint forces of a corner under a tyre force
# (the paper vehicle's figures, design position, body held) and of every
# corner after a load case (the spring the load case's own with model
# linkage), from the command line, the JSON and Lua; the table at 80
# columns; bad input refused with the model unchanged.
. tests/lib.sh
scratch forces
expect_exit 0 $KS -v $V --json -e 'forces FL fz=1000' -e 'forces FL fy=-1000' -e 'forces FL fx=-1000' \
  -e 'forces RL fz=1000' -e 'forces RL fx=-1000' -e 'forces FR fy=1000'
out > "$T/rest.jsonl"
# after a load case: every corner; with model linkage the spring from the
# 6x6 solve is the load case's own (an exact independent check: the load
# case's closure and springs, not this solve); brake 5 (outboard), inboard
# (the braking force at W), corner 3 ax=-4, gravity (F0 + change)
expect_exit 0 $KS -v $V --json -e 'corner 3 model=linkage' -e forces -e 'brake 5 model=linkage' -e forces \
  -e 'brake 5 model=linkage brakes=inboard' -e forces -e 'corner 3 ax=-4 model=linkage' -e forces \
  -e 'corner 3 gravity=on model=linkage' -e forces -e 'corner 3' -e forces
out > "$T/case.jsonl"
T=$T ks_lua <<'LUA' || fail "the forces' JSON does not hold the figures"
local json = dofile("tests/json.lua")
local function lines(name, n)
  local r = {}
  for l in io.lines(os.getenv("T") .. "/" .. name) do r[#r + 1] = json.decode(l) end
  assert(#r == n, name .. ": " .. n .. " JSON lines, got " .. #r)
  return r
end
local r = lines("rest.jsonl", 6)
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6g, want %.6g", what, a, b)) end
local function row(x, links, want, what)
  for k, name in ipairs(links) do near(x.links[name].force_N, want[k], 0.005, what .. " " .. name) end
  near(x.spring.force_N, want[#want], 0.005, what .. " spring")
  assert(x.residual_N < 1e-6 and x.residual_Nmm < 1e-3, what .. ": residual " .. x.residual_N .. " N, " .. x.residual_Nmm .. " N mm")
end
local front = { "N4-N51", "N4-N52", "N8-N91", "N8-N92", "N6-N7" }
local rear = { "N4-N5", "N6-N7", "N8-N9", "N10-N11", "N12-N13" }
row(r[1], front, { -311.66, 5.73, -233.07, 783.19, 201.23, 1162.82 }, "FL fz +1000")
row(r[2], front, { 386.19, 88.07, 167.63, -1507.32, -103.24, -75.75 }, "FL fy -1000")
row(r[3], front, { 496.14, -586.73, -2191.11, 1579.32, -35.01, -62.75 }, "FL fx -1000")
row(r[4], rear, { 242.02, -107.89, -174.65, 767.63, -272.56, 1189.28 }, "RL fz +1000")
row(r[5], rear, { 451.25, -394.87, 111.04, -750.20, 1575.36, 473.52 }, "RL fx -1000")
row(r[6], front, { 386.19, 88.07, 167.63, -1507.32, -103.24, -75.75 }, "FR fy +1000 (the mirror)")
-- the ball joints: both legs' forces on the carrier, the magnitude their length
local x = r[1]
for _, j in ipairs({ "N4", "N8", "N6" }) do
  local f = x.joints[j].force_N
  near(x.joints[j].magnitude_N, math.sqrt(f[1] ^ 2 + f[2] ^ 2 + f[3] ^ 2), 1e-9, j .. " magnitude")
end
near(x.joints.N6.magnitude_N, 201.23, 0.005, "the tie rod's joint carries the tie rod's force")
assert(x.corner == "FL" and x.tyre_force_N[3] == 1000 and x.contact_point_mm[1] == 1360, "the load said")
-- the rack: the tie rod's force on N7 along +Y (tension pulls the rack outboard, to the left)
assert(x.rack.force_N > 0 and x.rack.force_N < 201.23, "rack " .. x.rack.force_N)
-- a rear corner's rod is its toe link (no rack): named so, its force along +Y
-- the toe link's tension times nearly 1 (the link runs nearly along Y)
local rl = r[4]
assert(rl.rack == nil and rl.toe_link, "the rear's rod is called a toe link, not a rack")
local tl = rl.links["N8-N9"].force_N
assert(rl.toe_link.force_N * tl > 0 and math.abs(rl.toe_link.force_N) <= math.abs(tl)
  and math.abs(rl.toe_link.force_N) > 0.99 * math.abs(tl), "toe link " .. rl.toe_link.force_N .. " of " .. tl)
-- after the load cases
r = lines("case.jsonl", 12)
local corners = { "FL", "FR", "RL", "RR" }
local function same(case, f, what, gravity)
  for _, c in ipairs(corners) do
    local want = case.springs[c].force_N + (gravity and case.springs[c].static_N or 0)
    near(f.corners[c].spring.force_N, want, 1e-6, what .. " " .. c .. " spring")
    near(f.corners[c].spring.load_case_N, want, 1e-9, what .. " " .. c .. " load case's spring")
    assert(f.corners[c].residual_N < 1e-6, what .. " residual")
  end
  assert(f.note == nil, what .. ": no note with model linkage")
end
same(r[1], r[2], "corner 3 linkage")
near(r[2].corners.FL.tyre_force_N[2], 744.44, 0.005, "FL's side force on the carrier")
same(r[3], r[4], "brake 5")
near(r[4].corners.FL.spring.force_N, 831.53, 0.005, "brake 5 FL spring")
near(r[4].corners.RL.spring.force_N, -464.78, 0.005, "brake 5 RL spring")
assert(r[4].corners.FL.wheel_centre_mm == nil, "outboard brakes: at P")
same(r[5], r[6], "brake 5 inboard")
near(r[6].corners.FL.spring.force_N, 907.36, 0.005, "inboard FL spring")
local w = r[6].corners.FL.wheel_centre_mm
assert(w and math.abs(w[1] - 1360) < 20 and math.abs(w[3] - 300) < 20, "inboard: the braking force at W")
same(r[7], r[8], "corner 3 ax=-4")
near(r[8].corners.FR.spring.force_N, 1608.89, 0.005, "combined FR spring")
same(r[9], r[10], "gravity", true)
assert(r[10].gravity == true, "gravity said")
near(r[10].corners.FL.spring.force_N, 2829.71 - 1075.15, 0.01, "gravity FL spring: F0 + change")
-- model paper: the whole tyre force on the carrier, the difference said
local f = r[12]
assert(f.model == "paper" and f.note and f.note:find("differ from the load case's by FL [+-]%d"), "paper's note: " .. tostring(f.note))
for _, c in ipairs(corners) do
  local d = f.corners[c].spring.force_N - r[11].springs[c].force_N
  assert(math.abs(d) > 30, c .. ": the side force's share " .. d)
  assert(f.note:find(string.format("%s %+.2f", c, d), 1, true), c .. "'s difference in the note")
end
LUA
# from Lua: the command is the API's function
$KS -v $V -s /dev/stdin <<'LUA' || fail "forces from Lua"
local f = kinestat.forces("FL", { fz = 1000 })
assert(math.abs(f.links["N4-N51"].force_N + 311.66) < 0.005 and math.abs(f.spring.force_N - 1162.82) < 0.005, "forces FL fz=1000")
kinestat.corner(3, { model = "linkage" })
local all = kinestat.forces()
assert(math.abs(all.corners.FR.spring.force_N - 977.04) < 0.005, "forces after corner 3: " .. all.corners.FR.spring.force_N)
LUA
# the MacPherson front: the strut's side load at the top mount; the spring on the lower arm
sed 's/spring_on = "carrier"/spring_on = "lower_arm"/' $V > "$T/arm.lua"
expect_exit 0 $KS -v vehicles/macpherson.lua --json -e 'forces FL fy=-1000'
out > "$T/mac.json"
expect_exit 0 $KS -v "$T/arm.lua" --json -e 'forces FL fz=1000'
out > "$T/arm.json"
T=$T ks_lua <<'LUA' || fail "MacPherson and the spring on the arm"
local json = dofile("tests/json.lua")
local function read(n) return json.decode(assert(io.open(os.getenv("T") .. "/" .. n)):read("a")) end
local m = read("mac.json")
local s, axis = m.strut.side_load_N, nil
assert(#s == 3 and m.strut.side_load_magnitude_N > 100, "side load " .. tostring(m.strut.side_load_magnitude_N))
-- normal to the strut's axis N1 (1350, 650, 420) -> N3 (1320, 600, 760)
local a = { -30, -50, 340 }
assert(math.abs(s[1] * a[1] + s[2] * a[2] + s[3] * a[3]) < 1e-6, "the side load is normal to the axis")
assert(m.links["N8-N91"] and m.links["N6-N7"] and m.joints.N8 and m.rack, "MacPherson: arm, tie rod, rack")
local arm = read("arm.json")
assert(arm.links["N8-N91"] == nil and arm.links["N8-N92"] == nil, "no axial force in the loaded arm's legs")
assert(arm.lower_arm:find("no two%-force members"), "said: " .. tostring(arm.lower_arm))
assert(math.abs(arm.spring.force_N - 1000 / 0.6775) < 0.2, "1000 N over the arm's motion ratio 0.6775: " .. arm.spring.force_N)
assert(arm.joints.N8.magnitude_N > 900 and arm.arm_pivots.N91.radial_N and arm.arm_pivots.axial_N, "ball joint and pivots")
LUA
# the table: 80 columns, ASCII
for v in $V vehicles/macpherson.lua "$T/arm.lua"; do
  expect_exit 0 $KS -v "$v" -e 'forces FL fz=1000 fy=-500 fx=-300' -e 'corner 3 ax=-3 model=linkage' -e forces
  out | awk -v f="$v" 'length > 80 { print "     FAIL: " f ": a line of " length " columns: " $0; bad = 1 } END { exit bad }' || fails=$((fails + 1))
  out | LC_ALL=C grep -q '[^ -~]' && fail "$v: not ASCII"
done
expect_exit 0 $KS -v $V -e 'forces FL fz=1000'
expect_out_match '^N4-N51 +-311\.6619 +N$'
expect_out_match '^  force +1162\.8154 +N$'
expect_out_match '^residual: force +0\.0000 +N$'
# bad input: said, exit 1, the model and the last result unchanged
expect_refused "^kinestat: forces: unknown corner 'XX' \(accepted: FL, FR, RL, RR\)" -e 'forces XX fz=1000'
expect_refused "^kinestat: forces: unknown corner 'front'" -e 'forces front fz=1000'
expect_refused "^kinestat: forces: fz must be a finite number, not 'nan'" -e 'forces FL fz=nan'
expect_refused "^kinestat: forces: fy must be a finite number, not 'inf'" -e 'forces FL fy=inf'
expect_refused "^kinestat: forces: fx must be from -1e\+09 to 1e\+09" -e 'forces FL fx=-1e10'
expect_refused "^kinestat: forces FL: no tyre force given" -e 'forces FL'
expect_refused "^kinestat: forces: a tyre force needs its corner" -e 'forces fz=1000'
expect_refused "^kinestat: forces: no load case solved yet \(run corner AY, brake DECEL or accel AX first\)" -e forces
$KS -v $V -s /dev/stdin <<'LUA' || fail "a refused forces changed the model or the last result"
local before = kinestat.show("hardpoints")
kinestat.brake(5, { model = "linkage" })
for _, args in ipairs({ { "XX", { fz = 1 } }, { "FL", { fz = "nan" } }, { "FL" } }) do
  assert(not pcall(kinestat.forces, table.unpack(args)), "refused")
end
local r = kinestat.show("result")
assert(r.ax == -5 and math.abs(r.pitch_deg - 1.0730) < 6e-5, "the brake's result stays")
local after = kinestat.show("hardpoints")
local n = 0
for c, pts in pairs(before.hardpoints) do
  for p, v in pairs(pts) do
    local w = after.hardpoints[c][p]
    if type(v) == "table" then
      for i = 1, 3 do assert(w[i] == v[i], c .. "." .. p .. " moved") end
      n = n + 1
    else
      assert(w == v, c .. "." .. p .. " changed")
    end
  end
end
assert(n >= 4 * 12, "every point compared: " .. n)
assert(kinestat.forces().corners.FL.spring.force_N > 831, "forces after the refused ones")
LUA
finish
