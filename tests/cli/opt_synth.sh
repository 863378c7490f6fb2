# opt points=... targets=...: hardpoint synthesis from the command line and
# in batch (--json).  The issue's commands as typed, with their figures (the
# paper's front-left corner: N7 z 335.6721, N91+N92 z +18.7126, both
# +15.1385 and +17.5917); a curve target over wheel travel (a band, the
# plus-minus sign too) whose optimum is a minimum of the least squares by
# central differences of independent travel runs; a target the box cannot
# reach, reported with how near it came and the box limit that binds; keep=
# constraints that hold; a strut joint's box from the vehicle file; over=ay
# and over=steer; plot opt's data (export opt); Ctrl-C keeping the best so
# far (the tests' interrupt hook, no timing; its progress on a terminal in
# opt_synth_progress.sh); bad words refused naming them,
# the model unchanged.
. tests/lib.sh
scratch opt_synth
J() { "$KS" --json -v "$V" "$@"; }

# the issue's three figures, in one batch (the lines' records in order)
J -e 'opt points=front.N7.z targets=bump_steer_FL=0' \
  -e 'opt points=front.N91+N92.z targets=rc_height_front=100' \
  -e 'opt points=front.N7.z,front.N91+N92.z targets=bump_steer_FL=0,rc_height_front=100' > "$T/fig.jsonl" ||
  fail "the three figures: exit $?"
ks_lua "$T/fig.jsonl" <<'LUA' || fail "the three figures"
local t = dofile("tests/rows.lua")
local r = t.lines(arg[1])
local function pt(rec, name)
  for _, p in ipairs(rec.points) do if p.point .. "." .. p.axis == name then return p end end
  error("no row " .. name)
end
t.near(r[1].targets[1].before, -0.004690, 5e-7, "bump steer before")
t.near(pt(r[1], "front.N7.z").after, 335.6721, 5e-5, "N7 z")
t.near(pt(r[1], "front.N7.z").move, 3.6721, 5e-5, "N7 z move")
t.near(r[2].targets[1].before, 50.161, 5e-4, "roll centre before")
t.near(pt(r[2], "front.N91.z").move, 18.7126, 5e-5, "N91 z move")
t.near(pt(r[2], "front.N92.z").move, 18.7126, 5e-5, "N92 z move")
t.near(pt(r[3], "front.N7.z").move, 15.1385, 5e-5, "both: N7 z move")
t.near(pt(r[3], "front.N91.z").move, 17.5917, 5e-5, "both: N91 z move")
t.near(pt(r[3], "front.N92.z").move, 17.5917, 5e-5, "both: N92 z move")
for i = 1, 3 do
  assert(r[i].met == true and r[i].applied == false and r[i].on_box == "none", "record " .. i .. ": met, proposed")
  for _, q in ipairs(r[i].targets) do
    assert(q.met == true and q.along == "design" and q.weight == 1 and q.band == 0, "record " .. i .. " " .. q.quantity)
  end
  for _, p in ipairs(r[i].points) do
    assert(p.box_min == p.before - 50 and p.box_max == p.before + 50 and p.box_from == "+-", "the default box +-50 mm")
  end
end
LUA

# the issue's names: bump_steer_deg_per_mm (the first point's corner), a band
# with the plus-minus sign (UTF-8) or +-, over wheel travel; the same optimum
expect_exit 0 J -e 'opt points=front.N7.z targets=bump_steer_deg_per_mm=0±0.002 over=travel -40 40 10'
out > "$T/band1.json"
expect_exit 0 J -e 'opt points=front.N7.z targets=bump_steer_FL_deg_per_mm=0+-0.002 over=travel -40 40 10'
out > "$T/band2.json"
ks_lua "$T/band1.json" "$T/band2.json" "$KS" "$V" <<'LUA' || fail "the band over travel"
local t = dofile("tests/rows.lua")
local a, b = t.lines(arg[1])[1], t.lines(arg[2])[1]
assert(a.targets[1].quantity == "bump_steer_FL" and a.targets[1].band == 0.002 and a.targets[1].along == "travel",
  "the band's target row")
t.near(a.points[1].move, b.points[1].move, 1e-9, "the plus-minus sign and +- give one optimum")
-- the curve has 9 steps; check the least squares of the deviation outside the
-- band independently: travel runs of the vehicle with N7 set at the optimum
-- and +-0.05 mm from it (a minimum: both neighbours higher)
local n = 0
for _, c in ipairs(a.curves) do n = n + 1 end
assert(n == 9, "9 steps of the curve, not " .. n)
local v = kinestat.load(arg[4])
local function F(d)
  local w = kinestat.load(arg[4])
  w:set("front.N7", { dz = d })
  local s = 0
  for _, row in ipairs(w:travel("FL", -40, 40, 10).rows) do
    local x = row.bump_steer_deg_per_mm
    local e = x > 0.002 and x - 0.002 or x < -0.002 and x + 0.002 or 0
    s = s + (e / 0.001) ^ 2
  end
  return s / 9
end
local d = a.points[1].move
local f0, fp, fm = F(d), F(d + 0.05), F(d - 0.05)
t.near(f0, a.objective_after, 1e-6 * math.max(1, f0), "the objective from travel runs")
assert(fp > f0 and fm > f0, string.format("not a minimum: F(d-0.05) %.9g, F(d) %.9g, F(d+0.05) %.9g", fm, f0, fp))
-- it cannot stay inside the band over +-40 mm with N7 z alone: missed, by the worst deviation
assert(a.met == false and a.targets[1].met == false and a.missed:match("^bump_steer_FL by "), "missed: " .. tostring(a.missed))
LUA

# a target the box cannot reach: N7 z within +-2 mm for zero bump steer (3.67 mm away):
# on the box's max, the bound itself, and how near it came
expect_exit 0 J -e 'opt points=front.N7.z:2 targets=bump_steer_FL=0'
expect_out_match '"point":"front.N7","axis":"z","before":332,"after":334,"move":2,"box_min":330,"box_max":334,"box_from":"\+-","on_box":"max"'
expect_out_match '"met":false,"missed":"bump_steer_FL by 0\.0021[0-9]* deg/mm","on_box":"front\.N7\.z=max"'

# keep=: the motion ratio held while the roll centre rises by the lower
# arm's pivots: the ratio at most its value, at the design and along travel
expect_exit 0 J -e 'opt points=front.N91+N92.z targets=rc_height_front=100 keep=ratio_FL>=0.6'
expect_out_match '"keeps":\[\{"quantity":"ratio_FL","keep":">=","bound":0\.6,'
expect_out_match '"holds":true'
# a keep that binds: the roll centre's target is not met where the ratio must stay
expect_exit 0 J -e 'opt points=front.N91+N92.z targets=rc_height_front=100 keep=rc_height_front<=80'
ks_lua <<LUA || fail "a binding keep"
local r = dofile("tests/json.lua").decode(io.open("/tmp/ks_out.$$"):read("a"))
assert(r.keeps[1].holds == true and r.met == false, "the keep holds, the target is missed")
assert(math.abs(r.keeps[1].after - 80) < 1e-4, "the keep binds at 80 mm: " .. r.keeps[1].after)
LUA

# a strut joint's box is the vehicle file's strut_box (N3 z of the front: 522 .. 822)
expect_exit 0 J -e 'opt points=front.N3.z targets=K_FL=25'
expect_out_match '"point":"front.N3","axis":"z","before":672,"after":[0-9.]*,"move":[-0-9.e]*,"box_min":522,"box_max":822,"box_from":"strut_box"'

# over=ay: a quantity of the cornering equilibrium at each AY; over=steer: along the rack
expect_exit 0 J -e 'opt points=front.N92.z:10 targets=roll=0 over=ay 1 3 1'
expect_out_match '"over":"ay 1 \.\. 3 m/s\^2, 3 steps"'
expect_out_match '"along":"ay"'
expect_exit 0 J -e 'opt points=front.N7.y:5 targets=camber_FL=0 over=steer -10 10 10'
expect_out_match '"along":"steer"'

# plot opt's data: each target's curve before and after, and the target
expect_exit 0 "$KS" -v "$V" -e 'opt points=front.N7.z targets=bump_steer_FL=0' -e "export opt $T/opt.csv"
head -1 "$T/opt.csv" | grep -q '^travel_mm,before_bump_steer_FL_deg_per_mm,after_bump_steer_FL_deg_per_mm,target_bump_steer_FL_deg_per_mm$' ||
  fail "export opt's header: $(head -1 "$T/opt.csv")"
[ "$(wc -l < "$T/opt.csv")" = 22 ] || fail "export opt: $(wc -l < "$T/opt.csv") lines, want 22 (-50 .. 50 by 5)"
grep -q '^0,-0.00468979704[0-9]*,[-0-9.e]*,0$' "$T/opt.csv" || fail "export opt at 0 mm: $(grep '^0,' "$T/opt.csv")"
expect_refused 'plot opt: no opt points=\.\.\. yet' -e 'plot opt to terminal'

# Ctrl-C: the tests' hook raises SIGINT at the 5th poll (one a local run's
# evaluation); the record is the best point so far, and batch stops there (130)
expect_exit 130 env KINESTAT_TEST_INTERRUPT_AT=5 "$KS" --json -v "$V" \
  -e 'opt points=front.N7.yz,front.N6.z targets=bump_steer_FL=0,camber_gain_FL=-0.02 over=travel -40 40 10' \
  -e 'show vehicle'
expect_out_match '"interrupted":"Ctrl-C: the best point so far"'
expect_out_match '"starts":1,'
out | grep -q '"mass' && fail "Ctrl-C: the line after the opt ran"
expect_err_match "interrupted \(Ctrl-C\) in -e 'opt points="

# apply: one undoable change
expect_exit 0 J -e 'opt points=front.N7.z targets=bump_steer_FL=0 apply' -e 'show hardpoints' -e 'undo' -e 'show hardpoints'
expect_out_match '"N7":\[1185,370,335\.672[0-9]*\]'
[ "$(out | grep -c '"N7":\[1185,370,332\]')" -ge 1 ] || fail "undo did not restore N7"

# bad words, each refused naming it; the model as it was
expect_refused "opt: targets: unknown quantity 'bump_stear_FL' - did you mean 'bump_steer_FL'" \
  -e 'opt points=front.N7.z targets=bump_stear_FL=0'
expect_refused "opt points=front.N99.z: unknown hardpoint 'N99'|unknown hardpoint 'N99'" \
  -e 'opt points=front.N99.z targets=bump_steer_FL=0'
expect_refused "opt: points: 'front.N7.z:0': the box after ':' must be a number of mm > 0" \
  -e 'opt points=front.N7.z:0 targets=bump_steer_FL=0'
expect_refused "opt: points: FL.N7.z is given twice" -e 'opt points=front.N7.z,FL.N7.z targets=bump_steer_FL=0'
expect_refused "opt: targets: 'bump_steer_FL=x': expected QUANTITY=VALUE" -e 'opt points=front.N7.z targets=bump_steer_FL=x'
expect_refused "opt: targets: bump_steer_FL is given twice" -e 'opt points=front.N7.z targets=bump_steer_FL=0,bump_steer_FL=1'
expect_refused "opt: keep: 'ratio_FL=0.7' must be QUANTITY<=VALUE or QUANTITY>=VALUE" \
  -e 'opt points=front.N7.z targets=bump_steer_FL=0 keep=ratio_FL=0.7'
expect_refused "opt: over=travel\|steer\|ay goes with FROM TO STEP" -e 'opt points=front.N7.z targets=bump_steer_FL=0 over=travel'
expect_refused "opt: over=travel: no target changes along it \(roll_gradient does not\)" \
  -e 'opt points=front.N7.z targets=roll_gradient=1 over=travel -10 10 10'
expect_refused "opt: points= and targets= are needed" -e 'opt points=front.N7.z'
# a refused opt leaves the live model as it was
ks_lua "$V" <<'LUA' || fail "a refused opt changed the model"
local v = kinestat.load(arg[1])
local before = v:show("hardpoints").hardpoints.FL.N7[3]
assert(not pcall(v.opt, v, { points = "front.N7.z:0", targets = "bump_steer_FL=0", apply = true }))
assert(not pcall(v.opt, v, { points = "front.N7.z", targets = "nothing=0", apply = true }))
assert(v:show("hardpoints").hardpoints.FL.N7[3] == before)
LUA
finish
