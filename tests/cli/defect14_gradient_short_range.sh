#!/bin/sh
# tests/cli/defect14_gradient_short_range.sh - plot gradient 0 0.4 (a range
# shorter than the step 0.5) holds AY = 0 alone, where nothing rolls: it is
# refused with a message that says so and how to get two values, never "roll
# gradient nan" or a JSON null; export refuses it too and writes nothing.
# With two values the gradient is the secant's (roll at 0.4 m/s^2 times g /
# 0.4: 9.9527 deg/g, g = 9.80665).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect14
need gnuplot
msg='the range from 0 to 0\.4 by 0\.5 holds AY = 0 alone, where the vehicle does not roll: no gradient \(a STEP of at most 0\.4 gives two values\)$'
expect_exit 1 "$KS" -v "$V" -e 'plot gradient 0 0.4'
expect_err_match "^kinestat: plot gradient: $msg"
out | grep -qi 'nan' && fail "the chart says nan: $(out | grep -i nan)"
expect_exit 1 "$KS" -v "$V" --json -e 'plot gradient 0 0.4'
expect_err_match "^kinestat: plot gradient: $msg"
[ -s /tmp/ks_out.$$ ] && fail "JSON written for a refused gradient: $(out)"
expect_exit 1 "$KS" -v "$V" -e "export gradient 0 0.4 $T/g.csv"
expect_err_match "^kinestat: export gradient: $msg"
[ -e "$T/g.csv" ] && fail "export wrote $T/g.csv"
# going down, and a range of one point
expect_exit 1 "$KS" -v "$V" -e 'plot gradient 0 -0.4'
expect_err_match '^kinestat: plot gradient: the range from 0 to -0\.4 by -0\.5 holds AY = 0 alone, .*a STEP of at most 0\.4 gives two values\)$'
expect_exit 1 "$KS" -v "$V" -e 'plot gradient 0 0'
expect_err_match '^kinestat: plot gradient: the range from 0 to 0 holds AY = 0 alone, where the vehicle does not roll: no gradient \(give AY1 other than AY0\)$'
# the correct result with two values, and the model usable after the refusal
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "the gradient of 0 and 0.4"
local ok, e = pcall(kinestat.plot, "gradient", 0, 0.4, "to", "terminal")
assert(not ok and e:find("holds AY = 0 alone", 1, true), "refused in Lua: " .. tostring(e))
local g = kinestat.plot("gradient", 0, 0.4, 0.4, "to", "terminal")
local c = kinestat.corner(0.4)
local want = c.roll_deg * 9.80665 / 0.4
assert(math.abs(g.roll_gradient - want) <= 1e-12 * want, string.format("gradient %.15g, want %.15g", g.roll_gradient, want))
assert(string.format("%.4f", g.roll_gradient) == "9.9527", string.format("gradient %.6f", g.roll_gradient))
assert(#g.rows == 2, "rows " .. #g.rows)
LUA
finish
