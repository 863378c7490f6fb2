#!/bin/sh
# tests/cli/defect19_maxiter_unconverged.sh - corner 3 maxiter=1 failed with
# an error; as the man page says, it returns the state where the iteration
# stopped, marked converged: false with a warning, exit status 0: after one
# step that is the linear step (roll 3.0445 deg, the roll of analyze 3),
# with 1.49 mm of spring change still to go, and it is the last result (show
# result, plot roll).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect19
expect_exit 0 "$KS" -v "$V" -e 'corner 3 maxiter=1'
expect_out_match '^roll +3\.0445 +deg$'
expect_out_match '^iterations +1$'
expect_out_match '^converged +no$'
expect_out_match '^warning +not converged after 1 iteration: the largest$'
expect_out_match '^ +virtual-spring change is 1\.49 mm; the state$'
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "maxiter=1 in Lua"
local r = kinestat.corner(3, { maxiter = 1 })
assert(r.converged == false, "converged " .. tostring(r.converged))
assert(r.iterations == 1 and #r.history == 2, "iterations " .. r.iterations .. ", history " .. #r.history)
assert(r.roll_deg == kinestat.analyze(3).roll_deg, string.format("roll %.17g is not the linear step's", r.roll_deg))
assert(r.warning:find("^not converged after 1 iteration:"), r.warning)
assert(kinestat.show("result").converged == false, "the unconverged corner is not the last result")
-- each maxiter takes that many steps, and enough of them converge
for n = 2, 5 do
  local c = kinestat.corner(3, { maxiter = n })
  assert(c.iterations == n and c.converged == false, n .. ": " .. c.iterations .. " " .. tostring(c.converged))
end
local c = kinestat.corner(3, { maxiter = 6 })
assert(c.converged == true and c.iterations == 6 and string.format("%.4f", c.roll_deg) == "3.0526", "maxiter=6: " .. c.roll_deg)
LUA
# a batch that runs on after it, and the man page says so
expect_exit 0 "$KS" -v "$V" --json -e 'corner 3 maxiter=1' -e 'show result'
[ "$(out | sed -n 1p)" = "$(out | sed -n 2p)" ] || fail "show result is not the unconverged corner"
grep -q 'converged: no, with a warning' build/man/kinestat.1 || fail "the man page does not say what maxiter returns"
finish
