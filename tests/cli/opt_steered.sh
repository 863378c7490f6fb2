# opt strut on a steered model: K before is the K that analyze gives the
# steered model (the paper's front at rack 20 mm: 21.9060 N/mm), and K after
# the K analyze gives once the optimum is applied, for the paper's front and
# the MacPherson's, whose steered rest moves with its mounts.  (opt put the
# design position's N1 against the steered rest's S_H: K before 22.1805.)
. tests/lib.sh
for veh in $V vehicles/macpherson.lua; do
  expect_exit 0 $KS --json -v $veh -e 'steer 20' -e 'analyze' -e 'opt strut front apply' -e 'analyze' \
    -e 'opt strut both objective=roll 3'
  out > build/tests/out/opt_steered.jsonl
  ks_lua "$veh" <<'LUA' || fail "$veh steered by 20 mm: opt's K is not analyze's"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/opt_steered.jsonl") do r[#r + 1] = json.decode(l) end
local before, opt, after, roll = r[2], r[3], r[4], r[5]
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol,
    string.format("%s: %s = %s, want %.10g", arg[1], what, tostring(got), want))
end
if arg[1]:match("zhou2020") then near(before.corners.FL.K, 21.9060, 5e-5, "analyze's K at rack 20 mm") end
near(opt.K_before, before.corners.FL.K, 1e-9, "K before")
near(opt.motion_ratio_before, before.corners.FL.motion_ratio, 1e-9, "motion ratio before")
near(opt.K_after, after.corners.FL.K, 1e-9, "K after")
near(opt.motion_ratio_after, after.corners.FL.motion_ratio, 1e-9, "motion ratio after")
assert(opt.applied == true and opt.K_after > opt.K_before + 5)
-- the roll objective reports each axle's K at its optimum (the front's already optimal: as applied)
near(roll.max_K.K_front, after.corners.FL.K, 1e-6, "the roll objective's max-K K front")
LUA
done
finish
