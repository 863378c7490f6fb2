# The roll-stiffness commands beyond analyze and corner: compliance (bars,
# tyres and bushings's figures), set of the elastic parts with undo, opt and
# the sweeps with the bars and tyres, the loads chart and its CSV.
. tests/lib.sh
. tests/rollstiff_lib.sh
E=vehicles/elastic_zhou2020.lua

# compliance, paper front-left, bushing 5000 N/mm on all five links, ks 30:
# toe +0.0886 deg/kN, camber +0.0788 deg/kN, lateral 0.6848 mm/kN
expect_exit 0 $KS -v $V --json -e 'set front.bushing 5000' -e 'compliance FL'
out | sed -n 2p | grep -Eq '^\{"side_force":"1000 N at the contact point, inwards; body held",.*"corners":\{"FL":\{"toe_deg_per_kN":0\.0886[0-9]*,"camber_deg_per_kN":0\.0788[0-9]*,"lateral_mm_per_kN":0\.6848[0-9]*\}\},' ||
  fail "compliance FL, bushing 5000: $(out | sed -n 2p)"
expect_exit 0 $KS -v $V -e 'set front.bushing 5000' -e 'compliance front'
expect_out_match '^  toe \(\+ in\) +0\.0886 +0\.0886  deg/kN$'
expect_out_match '^  camber \(\+ out\) +0\.0788 +0\.0788  deg/kN$'
expect_out_match '^  lateral \(\+ in\) +0\.6848 +0\.6848  mm/kN$'
# the elastic vehicle: its bar's end holds the front carrier too (less compliance); every corner
ks_lua <<'LUA' || fail "compliance of the elastic vehicle"
local c = kinestat.load("vehicles/elastic_zhou2020.lua"):compliance().corners
for _, k in ipairs({ "FL", "FR", "RL", "RR" }) do
  assert(c[k].toe_deg_per_kN > 0 and c[k].camber_deg_per_kN > 0 and c[k].lateral_mm_per_kN > 0, k)
end
assert(c.FL.lateral_mm_per_kN < 0.6848 and c.FL.toe_deg_per_kN < 0.0886, "the bar stiffens the front carrier")
assert(c.FR.toe_deg_per_kN == c.FL.toe_deg_per_kN and c.RR.lateral_mm_per_kN == c.RL.lateral_mm_per_kN, "mirrored")
LUA
# no bushings: said, naming the corner and what to give
expect_exit 1 $KS -v $V -e 'compliance'
expect_err_match "^kinestat: compliance: front corner FL: bushing N4-N51: no rate > 0 given \(bushing = N/mm for every link, or bushings = \{ N51 = \.\.\. \}\)$"
expect_exit 1 $KS -v $V -e 'set RL.bushing 5000' -e 'compliance rear'
expect_err_match "^kinestat: compliance: rear corner RR: bushing"
expect_exit 1 $KS -v $E -e 'spring RL off' -e 'compliance RL'
expect_err_match "compliance: rear corner RL: the strut spring carries no load"

# set: a tyre rate, a bushing (all links or one), a bar's rate and points; each undoable
expect_exit 0 $KS -v $E --json -e "save $T/before.lua" -e 'corner 3' -e 'set front.tyre_rate 100' -e 'corner 3' \
  -e 'set rear.tyre_rate 100' -e 'set RL.bushings.N7 9000' -e 'set front.bushing 4000' -e 'compliance RL' \
  -e 'set front.antiroll_bar.rate 40' -e 'corner 3' -e 'set front.antiroll_bar.link 1380 610 400' -e 'corner 3' \
  -e undo -e undo -e undo -e undo -e undo -e undo -e 'corner 3' -e "save $T/after.lua"
roll() { out | sed -n "$1p" | sed 's/.*"roll_deg":\([-0-9.e]*\).*/\1/'; }
[ "$(roll 2)" = "$(roll 19)" ] || fail "undo did not give the first roll back: $(roll 2) and $(roll 19)"
cmp -s "$T/before.lua" "$T/after.lua" || fail "undo did not give the tyres, bushings and bar back: $(diff "$T/before.lua" "$T/after.lua")"
ks_lua "$(roll 2)" "$(roll 4)" "$(roll 10)" "$(roll 12)" <<'LUA' || fail "set changes the roll as a tyre, a bar should"
local r0, soft, stiff, link = tonumber(arg[1]), tonumber(arg[2]), tonumber(arg[3]), tonumber(arg[4])
assert(math.abs(r0 - 1.7692) < 5e-4, "elastic vehicle, corner 3: " .. r0)
assert(soft > r0 + 0.01, "softer front tyres roll more")
assert(stiff < soft - 0.1, "a stiffer bar rolls less")
assert(link ~= stiff, "moving the drop link's end changes the roll")
LUA
out | sed -n 3p | grep -q '"changed":"set front.tyre_rate 100"' || fail "set front.tyre_rate: $(out | sed -n 3p)"
out | sed -n 13p | grep -q '"undone":"set front.antiroll_bar.link 1380 610 400"' || fail "undo: $(out | sed -n 13p)"
out | sed -n 8p | grep -q '"RL":{"toe_deg_per_kN":' || fail "compliance RL after set: $(out | sed -n 8p)"
expect_exit 0 $KS -v $E -e 'set FL.antiroll_bar.rate 30' -e 'show vehicle'
expect_out_match '^changes to undo +1$'

# opt strut ... objective=roll and the sweeps corner with the bars and tyres
ks_lua <<'LUA' || fail "opt and the sweeps with the bar"
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6f, want %.6f", what, a, b)) end
local paper = kinestat.load("vehicles/zhou2020.lua")
local e = kinestat.load("vehicles/elastic_zhou2020.lua")
local o0 = paper:opt("strut", "front", 3, { objective = "roll" })
local o1 = e:opt("strut", "front", 3, { objective = "roll" })
near(o1.roll_before_deg, 1.7692, 5e-4, "opt: the roll before, with the bar and tyres")
assert(o1.roll_deg < o1.roll_before_deg and o1.roll_deg < o0.roll_deg - 0.5, "opt's min roll with the bar")
e:set("front.antiroll_bar.rate", 40)
local o2 = e:opt("strut", "front", 3, { objective = "roll" })
assert(o2.roll_deg < o1.roll_deg - 0.2, "a stiffer bar changes opt's min-roll answer")
near(o2.roll_before_deg, e:corner(3).roll_deg, 1e-9, "opt's roll before is corner's")
-- sweep ay: the bar and tyres in every row
e:set("front.antiroll_bar.rate", 20)
local s = e:sweep("ay", 0, 6, 3).rows
near(s[2].roll_deg, 1.7692, 5e-4, "sweep ay at 3 with the bar and tyres")
near(paper:sweep("ay", 0, 6, 3).rows[2].roll_deg, 3.0526, 5e-4, "sweep ay at 3, paper")
-- sweep POINT: the linear roll (analyze's) and the equilibrium (corner's) with the bar
local p = e:sweep("front.N3", "z", 672, 700, 28, "corner").rows
near(p[1].roll_deg, e:analyze(3).roll_deg, 1e-9, "sweep POINT's linear roll with the bar")
near(p[1].roll_eq_deg, 1.7692, 5e-4, "sweep POINT's equilibrium roll with the bar")
assert(p[2].roll_eq_deg < p[1].roll_eq_deg, "N3 up: less roll")
LUA

# plot loads / export loads: each axle's roll stiffness and load transfer against AY
expect_exit 0 $KS -v $E -e "export loads 0 7 1 $T/loads.csv" -e 'corner 3' -e 'analyze 1e-6'
expect_out_match '^columns +ay k_front_Nm_per_deg k_rear_Nm_per_deg$'
expect_out_match '^ +transfer_front_N transfer_rear_N lift_off$'
expect_out_match '^rows +8$'
unwrap /tmp/ks_out.$$ | grep -Eq '^warning +a wheel lifts off from AY = 6 m/s\^2: beyond it the result is not physical$' ||
  fail "export loads: the lift-off warning: $(grep -A1 '^warning' /tmp/ks_out.$$)"
expect_err_match '^kinestat: warning: a wheel lifts off from AY = 6 m/s\^2'
head -1 "$T/loads.csv" | grep -qx 'ay,k_front_Nm_per_deg,k_rear_Nm_per_deg,transfer_front_N,transfer_rear_N,lift_off' ||
  fail "loads.csv header: $(head -1 "$T/loads.csv")"
ks_lua "$T/loads.csv" <<'LUA' || fail "the loads chart's rows"
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6f, want %.6f", what, a, b)) end
local rows = {}
for l in io.lines(arg[1]) do
  local t = {}
  for x in l:gmatch("[^,]+") do t[#t + 1] = tonumber(x) end
  if t[1] then rows[#rows + 1] = t end
end
assert(#rows == 8, "8 rows")
local e = kinestat.load("vehicles/elastic_zhou2020.lua")
local a, c = e:analyze(0), e:corner(3)
-- at AY 0 the design position's roll stiffness; at 3 the roll moment of each axle's wheels per degree
near(rows[1][2], a.axles.front.roll_stiffness_Nm_per_deg, 1e-6, "front stiffness at AY 0")
near(rows[1][3], a.axles.rear.roll_stiffness_Nm_per_deg, 1e-6, "rear stiffness at AY 0")
near(rows[2][2], a.axles.front.roll_stiffness_Nm_per_deg, 1e-3 * rows[1][2], "front stiffness at AY 1 ~ the linear one")
near(rows[4][4], c.axles.front.load_transfer_N, 1e-6, "front transfer at 3 = corner's")
near(rows[4][5], c.axles.rear.load_transfer_N, 1e-6, "rear transfer at 3 = corner's")
near(rows[4][2], 2 * 770 * c.axles.front.load_transfer_N * 1e-3 / c.roll_deg, 0.5, "front stiffness = transfer x track / roll")
for i = 1, 8 do assert(rows[i][6] == (i >= 7 and 1 or 0), "lift-off from AY 6, row " .. i) end
LUA
expect_exit 0 $KS -v $V -e "export loads 0 3 $T/p.csv"
[ "$(wc -l < "$T/p.csv")" = 8 ] || fail "export loads 0 3: STEP 0.5 by default ($(wc -l < "$T/p.csv") lines)"
grep -q '^3,458\.45[0-9]*,426\.69[0-9]*,908\.74[0-9]*,856\.92[0-9]*,0$' "$T/p.csv" || fail "paper's loads at 3: $(tail -1 "$T/p.csv")"
[ -s /tmp/ks_err.$$ ] && fail "no lift-off, yet a warning: $(err)"
expect_exit 1 $KS -v $V -e 'plot loads 3'
expect_err_match "plot loads: AY1 \(m/s\^2\) is missing; usage: plot loads AY0 AY1 \[STEP\] \[model=paper\|linkage\]"
finish
