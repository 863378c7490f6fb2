# corner: steady-state cornering to equilibrium, the paper's vehicle at AY 3
# m/s^2 (roll, pitch, heave, CG, the struts), a spring off and on again, and
# the linkage solver checked
. tests/lib.sh
expect_exit 0 $KS -v $V --json -e 'corner 3.0' -e 'spring RR off' -e 'corner 3.0' -e 'spring RR on' -e 'corner 3.0' -e 'corner 3 model=linkage check'
out > build/tests/out/corner.jsonl
ks_lua <<'LUA' || fail "corner JSON does not hold the cornering table figures"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/corner.jsonl") do r[#r + 1] = json.decode(l) end
assert(#r == 6, "six JSON lines, got " .. #r)
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6g, want %.6g", what, a, b)) end
local a, off, back, lk = r[1], r[3], r[5], r[6]
assert(a.model == "paper" and a.converged == true and a.ay == 3)
near(a.roll_deg, 3.053, 0.01, "roll"); near(a.pitch_deg, 0.005, 0.01, "pitch")
near(a.cg[1], 0.08, 0.1, "cg x"); near(a.cg[2], -47.93, 0.1, "cg y"); near(a.cg[3], 900.08, 0.1, "cg z")
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  assert(type(a.springs[c].length_change_mm) == "number" and type(a.springs[c].force_N) == "number", c)
end
assert(#a.history == a.iterations + 1, "history has the design position and every iteration")
local last = a.history[#a.history]
near(last.roll_deg, a.roll_deg, 1e-12, "last history row"); assert(#last.dl == 4 and #last.cg == 3)
assert(a.history[1].roll_deg == 0, "history starts at the design position")
near(off.roll_deg, 5.694, 0.01, "RR off roll"); near(off.pitch_deg, -1.710, 0.01, "RR off pitch")
near(off.cg[1], -26.72, 0.1, "RR off cg x"); near(off.cg[2], -89.29, 0.1, "cg y"); near(off.cg[3], 859.52, 0.1, "cg z")
assert(off.springs.RR.force_N == 0 and off.springs.RR.on == false, "RR carries no load")
-- spring RR on restores the four-spring answer exactly
assert(back.roll_deg == a.roll_deg and back.pitch_deg == a.pitch_deg and back.heave_mm == a.heave_mm, "spring on restores exactly")
assert(back.cg[1] == a.cg[1] and back.cg[2] == a.cg[2] and back.cg[3] == a.cg[3])
near(lk.roll_deg, 2.795, 0.01, "linkage roll"); near(lk.check.roll_deg, 2.795, 0.01, "check roll")
assert(math.abs(lk.difference.roll_deg) < 0.01 and math.abs(lk.difference.heave_mm) < 0.1, "solvers agree")
LUA
# the table
expect_exit 0 $KS -v $V -e 'corner 3 check'
expect_out_match '^roll +3\.0526 +deg'
expect_out_match 'exact check'
# bad input: usage messages naming the accepted values; exit 1
for a in '' 'x' 'inf' 'nan'; do
  expect_exit 1 $KS -v $V -e "corner $a"
  expect_err_match 'usage: corner AY \[ax=AX\] \[model=paper\|linkage\] \[bias=P\]'
done
expect_exit 1 $KS -v $V -e 'corner 3 model=adams'
expect_err_match "unknown model 'adams' \(accepted: paper, linkage\)"
expect_exit 1 $KS -v $V -e 'spring XX off'
expect_err_match "spring: unknown axle or corner 'XX' \\(accepted: front, rear, FL, FR, RL, RR\\); usage: spring AXLE_OR_CORNER off\\|on\\|RATE"
# a failing corner names the corner, AY and iteration, and leaves the model and the last result
printf 'corner 3\ncorner 20\nshow result\n' | $KS --plain --json -v $V > build/tests/out/corner20.out 2> build/tests/out/corner20.err
grep -Eq '^kinestat: corner: at AY = 20 m/s\^2: iteration [0-9]+: (front|rear) corner (FL|FR|RL|RR): cannot close' build/tests/out/corner20.err || fail "corner 20: $(cat build/tests/out/corner20.err)"
[ "$(sed -n 1p build/tests/out/corner20.out)" = "$(sed -n 2p build/tests/out/corner20.out)" ] || fail "failed corner changed the last result"
# spring front sets both sides; rates
expect_exit 0 $KS -v $V --json -e 'spring front 45' -e 'analyze'
out | sed -n 2p | grep -q '"FR":{[^}]*"ks":45' || fail "spring front 45 did not reach FR"
# rates and coordinates beyond what can be computed are refused, the model kept
expect_exit 1 $KS -v $V -e 'spring RR 1e300'
expect_err_match "spring: RATE \\(N/mm\\) must be from 0 to 1e\\+06, not '1e300'"
expect_exit 1 $KS -v $V -e 'set front.N3 1e160 2 3'
expect_err_match 'set front.N3: front corner FL: N3: coordinate x = 1e\+160 mm is out of range'
# an iteration stopped before it converged (here after 2 steps) returns the
# state it reached, marked converged: false, with a warning naming the steps
# and the largest spring change, and it is the last result
expect_exit 0 $KS -v $V --json -e 'corner 3 maxiter=2' -e 'show result'
out | sed -n 1p | grep -q '"iterations":2,"converged":false,"warning":"not converged after 2 iterations: the largest virtual-spring change is 0.0978 mm' ||
  fail "maxiter: $(out | head -c 400)"
[ "$(out | sed -n 1p)" = "$(out | sed -n 2p)" ] || fail "the unconverged result is not the last result"
expect_exit 1 $KS -v $V -e 'corner 3 maxiter=0'
expect_err_match 'maxiter must be a whole number from 1 to 200'
finish
