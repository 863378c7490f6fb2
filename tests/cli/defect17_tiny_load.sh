#!/bin/sh
# tests/cli/defect17_tiny_load.sh - the convergence tolerance was absolute
# (1e-6 mm), so corner 2e-8 returned roll 0 after 0 iterations and plot
# gradient 0 2e-8 1e-8 gave 0 deg/g.  Relative for tiny loads, corner 2e-8
# takes the linear step: its roll is 2e-8/3 that of the linear step at 3
# m/s^2 (analyze 3: 3.0445 deg), and the gradient at tiny AY is the linear
# step's, 3.0445 deg / 3 m/s^2 x g = 9.9523 deg/g (g = 9.80665; the 10.08 deg/g
# of plot gradient 0 7 holds the nonlinear rise up to 7 m/s^2).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect17
need gnuplot
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "corner and plot gradient at a tiny load"
local lin = kinestat.analyze(3).roll_deg
local c3 = kinestat.corner(3)
assert(c3.history[2].roll_deg == lin, "corner 3's linear step is analyze 3's")
assert(string.format("%.4f", lin) == "3.0445", "analyze 3 roll " .. lin)
for _, ay in ipairs({ 2e-8, 1e-12, -5e-9 }) do
  local c = kinestat.corner(ay)
  local want = lin * ay / 3
  assert(c.converged and c.iterations >= 1, string.format("corner %g: %d iterations, converged %s", ay, c.iterations, tostring(c.converged)))
  assert(c.roll_deg ~= 0 and math.abs(c.roll_deg - want) <= 1e-9 * math.abs(want),
    string.format("corner %g: roll %.17g deg, want %.17g", ay, c.roll_deg, want))
end
local g = kinestat.plot("gradient", 0, 2e-8, 1e-8, "to", "terminal")
local want = lin / 3 * 9.80665
assert(math.abs(g.roll_gradient - want) <= 1e-9 * want, string.format("gradient %.15g, want %.15g", g.roll_gradient, want))
assert(string.format("%.4f", g.roll_gradient) == "9.9523", string.format("gradient %.6f", g.roll_gradient))
-- and the larger range holds the nonlinear rise
local g7 = kinestat.plot("gradient", 0, 7, "to", "terminal")
assert(string.format("%.2f", g7.roll_gradient) == "10.08", string.format("gradient 0..7 %.4f", g7.roll_gradient))
LUA
# (the table writes angles with fixed decimals: the roll's digits are the
# JSON's and Lua's, above; the table shows the step taken)
expect_exit 0 "$KS" -v "$V" -e 'corner 2e-8'
expect_out_match '^roll +0\.0000 +deg$'
expect_out_match '^iterations +1$'
expect_out_match '^converged +yes$'
finish
