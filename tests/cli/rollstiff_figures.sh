# Roll stiffness as real cars have it (bars, tyres and bushings) through the
# commands: the figures of a 20 N m/deg front bar and of 150 N/mm tyres from
# corner and its check, the split of analyze and corner, wheel loads and load
# transfer, lift-off; the paper's vehicle keeps its figures and shows the new
# sections in words.
. tests/lib.sh
. tests/rollstiff_lib.sh
variant bar "$BAR" ""
variant tyres "tyre_rate = 150" "tyre_rate = 150"

# the bar's and the tyres' figures, from both solvers (corner AY check)
ks_lua "$T" <<'LUA' || fail "the bar's and the tyres' figures through corner and corner check"
local T = arg[1]
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6f, want %.6f", what, a, b)) end
local bar = kinestat.load(T .. "/bar.lua")
local r = bar:corner(3, "check")
for _, s in ipairs({ { r, "corner" }, { r.check, "check" } }) do
  local x, w = s[1], s[2]
  near(x.roll_deg, 1.1954, 5e-4, w .. " roll with the front bar")
  near(x.pitch_deg, 0.0148, 5e-4, w .. " pitch with the front bar")
  near(x.cg[1], 0.232, 2e-3, w .. " CG x"); near(x.cg[2], -18.776, 2e-3, w .. " CG y"); near(x.cg[3], 899.671, 2e-3, w .. " CG z")
end
near(r.roll_deg, r.check.roll_deg, 0.002, "paper - check roll")
-- the bar's twist and torque: 20 N m per degree of twist, both solvers alike
near(r.axles.front.bar_torque_Nm, 20 * r.axles.front.bar_twist_deg, 1e-9, "bar torque = rate x twist")
near(r.axles.front.bar_twist_deg, r.check.axles.front.bar_twist_deg, 1e-4, "bar twist, check")
assert(r.axles.front.bar_twist_deg > 0, "the inner (left) wheel droops: the bar twists +")
assert(r.axles.rear.bar_twist_deg == nil and r.axles.rear.bar_Nm_per_deg == 0, "no rear bar: no twist, 0 N m/deg")
near(r.axles.front.bar_Nm_per_deg, 1365.36, 0.01, "front bar's roll stiffness")
local t = kinestat.load(T .. "/tyres.lua"):corner(3, "check")
near(t.roll_deg, 3.4933, 5e-4, "roll with tyre_rate 150"); near(t.cg[2], -54.838, 2e-3, "CG y with tyre_rate 150")
near(t.check.roll_deg, 3.4933, 5e-4, "check roll with tyre_rate 150")
-- each tyre carries its load change: compression = change / 150 N/mm
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  near(t.wheels[c].tyre_dz_mm, t.wheels[c].change_N / 150, 1e-4, c .. " tyre compression")
  near(t.check.wheels[c].tyre_dz_mm, t.wheels[c].tyre_dz_mm, 1e-3, c .. " tyre compression, check")
end
-- a very stiff tyre gives the rigid tyre's figures back (to 0.001 deg)
local stiff = kinestat.load("vehicles/elastic_zhou2020.lua")
stiff:set("front.tyre_rate", 1e6); stiff:set("rear.tyre_rate", 1e6)
near(stiff:corner(3).roll_deg, 1.1954, 1e-3, "front bar, tyres of 1e6 N/mm")
-- the linear roll step with the bar is the exact solution's slope at AY -> 0
local lin = bar:analyze(1).roll_deg
near(bar:corner(1e-3, "check").check.roll_deg * 1e3, lin, 1e-4 * lin, "analyze = slope of the exact roll at AY -> 0")
near(bar:corner(1e-3).roll_deg * 1e3, lin, 1e-4 * lin, "analyze = slope of corner's roll at AY -> 0")
LUA

# the split, the front share, the gradient and the wheel loads (their JSON keys)
ks_lua "$T" <<'LUA' || fail "roll-stiffness split, wheel loads and load transfer"
local T = arg[1]
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6f, want %.6f", what, a, b)) end
local paper = kinestat.load("vehicles/zhou2020.lua")
local bar = kinestat.load(T .. "/bar.lua")
local deg = math.pi / 180
for _, cmd in ipairs({ "analyze", "corner" }) do
  local p, b = paper[cmd](paper, 3), bar[cmd](bar, 3)
  -- the springs: sum K y^2 (K 22.1871 and 21.2105 N/mm at y 770 and 760 mm)
  near(p.axles.front.springs_Nm_per_deg, 2 * 22.1871 * 770 ^ 2 * 1e-3 * deg, 0.02, cmd .. " front springs")
  near(p.axles.rear.springs_Nm_per_deg, 2 * 21.2105 * 760 ^ 2 * 1e-3 * deg, 0.02, cmd .. " rear springs")
  near(p.axles.front.roll_stiffness_Nm_per_deg, p.axles.front.springs_Nm_per_deg, 1e-9, cmd .. " paper: springs only")
  assert(p.axles.front.bar_Nm_per_deg == 0 and p.axles.front.tyres_Nm_per_deg == nil, cmd .. ": paper has no bar, rigid tyres")
  near(p.front_share_pct, 51.778, 5e-3, cmd .. " paper's front share")
  near(p.axles.front.share_pct + p.axles.rear.share_pct, 100, 1e-9, cmd .. " shares add up")
  -- the bar: in parallel with the front springs; the front share grows
  near(b.axles.front.roll_stiffness_Nm_per_deg, b.axles.front.springs_Nm_per_deg + b.axles.front.bar_Nm_per_deg, 1e-6,
    cmd .. " springs + bar")
  near(b.front_share_pct, 100 * b.axles.front.roll_stiffness_Nm_per_deg / b.roll_stiffness_Nm_per_deg, 1e-9, cmd .. " front share")
  assert(b.front_share_pct > p.front_share_pct + 10, cmd .. ": the bar moves the share forward")
  -- static loads from m g (g = 9.80665) by the lever rule, adding up to m g
  local sum = 0
  for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
    sum = sum + b.wheels[c].static_N
    near(b.wheel_loads[c], b.wheels[c].static_N + b.wheels[c].change_N, 1e-9, cmd .. " " .. c .. " load")
    assert(b.wheels[c].lift_off == false, cmd .. " no lift-off at 3")
  end
  near(sum, 1000 * 9.80665, 1e-6, cmd .. " static loads add up to m g")
  near(b.wheels.FL.static_N, 9806.65 * 1340 / 2700 / 2, 1e-6, cmd .. " FL static load")
  -- the load transfer of each axle: (change right - change left) / 2, the front's grows with the bar
  near(b.axles.front.load_transfer_N, (b.wheels.FR.change_N - b.wheels.FL.change_N) / 2, 1e-9, cmd .. " transfer")
  assert(b.axles.front.load_transfer_N > p.axles.front.load_transfer_N + 300, cmd .. ": the front transfer grows with the bar")
  assert(b.axles.rear.load_transfer_N < p.axles.rear.load_transfer_N, cmd .. ": the rear transfer shrinks")
  -- the roll gradient: roll / (AY / g)
  near(b.roll_gradient_deg_per_g, b.roll_deg / (3 / 9.80665), 1e-9, cmd .. " roll gradient")
end
-- the paper's linear figures: 3.0445 deg at 3, 9.9523 deg/g, transfer front 907.80 N
local a = paper:analyze(3)
near(a.roll_deg, 3.0445, 5e-5, "analyze roll"); near(a.roll_gradient_deg_per_g, 9.9523, 5e-4, "analyze gradient")
near(a.axles.front.load_transfer_N, 907.80, 0.01, "analyze front transfer")
near(paper:corner(3).roll_deg, 3.0526, 5e-5, "corner roll of the paper's vehicle")
-- at AY = 0 no change, and the gradient of the linear step
local z = bar:analyze()
assert(z.wheels.FL.change_N == 0 and z.axles.front.bar_twist_deg == 0, "analyze 0: at rest")
near(z.roll_gradient_deg_per_g, bar:analyze(9.80665).roll_deg, 1e-9, "gradient at AY 0: the linear one")
LUA

# the paper's vehicle: the old figures and keys stay; bar 0, tyres rigid, in words (never NaN)
expect_exit 0 $KS -v $V -e 'analyze 3.0'
expect_out_match '^roll q4 +3\.0445  deg$'
expect_out_match '^anti-roll bars +front none, rear none$'
expect_out_match '^tyres +rigid \(no tyre_rate given\)$'
expect_out_match '^  anti-roll bar +0\.0000 +0\.0000  N m/deg$'
expect_out_match '^  tyres \(in series\) +rigid +rigid  N m/deg$'
expect_out_match '^  bar twist +no bar +no bar  deg$'
expect_out_match '^  tyre compression +rigid +rigid +rigid +rigid  mm$'
expect_out_match '^  springs \(struts\) +459\.18[0-9]* +427\.64[0-9]*  N m/deg$'
expect_out_match '^front share +51\.778[0-9]  %$'
out | grep -qi nan && fail "analyze shows a NaN"
# tables of 80 columns at most: every line from the new sections on
out | sed -n '/^anti-roll bars/,$p' | awk 'length > 80 { bad = 1; print "wide: " $0 } END { exit bad }' ||
  fail "analyze's roll-stiffness tables are wider than 80 columns"
expect_exit 0 $KS -v $V --json -e 'analyze 3.0'
for k in '"roll_deg":3\.044' '"pitch_deg":' '"axles":\{"front":\{"springs_Nm_per_deg":459\.18' \
    '"bar_Nm_per_deg":0,"tyres_Nm_per_deg":null,"roll_stiffness_Nm_per_deg":459\.18' \
    '"roll_gradient_deg_per_g":9\.952' '"wheel_loads":\{"FL":1525\.7[0-9]*,"FR":3341\.3[0-9]*,'; do
  expect_out_match "$k"
done
out | grep -qi nan && fail "analyze --json shows a NaN"
expect_exit 0 $KS -v vehicles/elastic_zhou2020.lua -e 'corner 3.0 check'
out | sed -n '/^anti-roll bars/,/^iterations$/p;/^exact check/,$p' |
  awk 'length > 80 { bad = 1; print "wide: " $0 } END { exit bad }' || fail "corner's roll-stiffness tables are wider than 80 columns"
expect_out_match '^anti-roll bars +front 20 N m/deg, rear none$'
expect_out_match '^tyres +150 N/mm on all four$'
expect_out_match '^  tyres \(in series\) +3104\.41[0-9]* +3024\.30[0-9]*  N m/deg$'
expect_out_match '^    bar twist +9\.20[0-9]* +no bar  deg$'

# lift-off: a warning in the record, in the table and on stderr; the loads stay numbers
expect_exit 0 $KS -v vehicles/elastic_zhou2020.lua --json -e 'corner 6'
expect_out_match '"FL":\{"static_N":2433\.5[0-9]*,"change_N":-2[0-9.]*,"tyre_dz_mm":-[0-9.]*,"lift_off":true\}'
expect_out_match '"lift_off_warning":"wheel FL lifts off \(load -210 N\): beyond lift-off the result is not physical"'
expect_err_match '^kinestat: warning: wheel FL lifts off \(load -210 N\): beyond lift-off the result is not physical$'
expect_exit 0 $KS -v vehicles/elastic_zhou2020.lua -e 'corner 6'
expect_out_match '^warning +wheel FL lifts off'
expect_out_match '^  lifts off +yes +no +no +no$'
expect_exit 0 $KS -v vehicles/elastic_zhou2020.lua -e 'corner 3'
[ -s /tmp/ks_err.$$ ] && fail "corner 3 warns: $(err)"
finish
