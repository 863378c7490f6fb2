# The lessons as a class reads them: a "Predict:" question that wraps goes on
# on the next line (indented by two), never after a blank line in the middle
# of its sentence; and no lesson prints a negative zero (-0.000000), on any
# of the shipped vehicles: every %f number is written by kinestat.fixed,
# the writer of the tables and of explain.
. tests/lib.sh
scratch teach_lessons
export KINESTAT_INIT=
for veh in zhou2020 macpherson elastic_zhou2020; do
  for f in scripts/lessons/lesson*.lua; do
    name=$(basename "$f" .lua)
    "$KS" -s "$f" "$veh" < /dev/null > "$T/$name.$veh" 2>&1 || fail "$name on $veh: exit status $?"
    # each question: from "Predict:" to "(think", continuation rows only
    awk '/^Predict: / { q = 1; next } q && /^\(think/ { q = 0; next } q && !/^  [^ ]/ { bad = 1; print }
      END { exit bad }' "$T/$name.$veh" > "$T/bad" ||
      fail "$name on $veh: a question broken by '$(head -1 "$T/bad")': $(grep -A3 '^Predict' "$T/$name.$veh" | head -8)"
    grep -En -- '(^|[^0-9.e])-0(\.0+)?([^0-9.]|$)' "$T/$name.$veh" > "$T/neg" &&
      fail "$name on $veh prints a negative zero: $(head -3 "$T/neg")"
  done
done
# the questions whole, one sentence each (the roll of the paper's Table 4
# linear step, 3.0445 deg; the equilibrium's, 3.0526)
joined() { awk 'NR > 1 && /^  [^ ]/ { sub(/^ +/, ""); prev = prev " " $0; next } NR > 1 { print prev } { prev = $0 } END { print prev }' "$1"; }
joined "$T/lesson4_cornering.zhou2020" > "$T/l4"
grep -qx 'Predict: the linear step says 3\.0445 deg of roll at 3 m/s^2\. Will the equilibrium roll more or less?' "$T/l4" ||
  fail "lesson 4's first question: $(grep Predict "$T/l4" | head -1)"
grep -qx "Predict: the paper's Table 4 says 5\.67 deg\. With all four springs kinestat says 3\.05\. What could the paper's vehicle lack?" "$T/l4" ||
  fail "lesson 4's second question: $(grep Predict "$T/l4" | tail -1)"
joined "$T/lesson5_optimisation.zhou2020" | grep -qx "Predict: with both axles' optima applied, how much of the 3\.053 deg of roll is left?" ||
  fail "lesson 5's question: $(grep -A1 Predict "$T/lesson5_optimisation.zhou2020")"
joined "$T/lesson1_line_and_twist.zhou2020" | grep -qx "Predict: move the tie rod's inner joint N7 10 mm up\. Is the old S_H still reciprocal to the moved tie rod?" ||
  fail "lesson 1's second question: $(grep -A2 Predict "$T/lesson1_line_and_twist.zhou2020" | tail -3)"
# lesson 4's iterations: the design position has no pitch, written 0.000000
grep -q '^  iteration 0: roll 0\.000000 deg, pitch 0\.000000 deg, heave 0\.0000 mm$' "$T/lesson4_cornering.zhou2020" ||
  fail "lesson 4's iteration 0: $(grep 'iteration 0' "$T/lesson4_cornering.zhou2020")"
grep -q '^  iteration 6: roll 3\.052580 deg, pitch 0\.005398 deg, heave 1\.3608 mm$' "$T/lesson4_cornering.zhou2020" ||
  fail "lesson 4's iteration 6: $(grep 'iteration 6' "$T/lesson4_cornering.zhou2020")"
# kinestat.fixed itself: decimals as asked, never -0, the sign of a number kept
ks_lua <<'LUA' || fail "kinestat.fixed"
local f = kinestat.fixed
local function eq(got, want) assert(got == want, string.format("%q, want %q", got, want)) end
eq(f(-1e-9, 6), "0.000000")
eq(f(-0.0), "0.0000")
eq(f(-4e-5, 4), "0.0000")
eq(f(-3.14159, 2), "-3.14")
eq(f(22.18714, 4), "22.1871")
eq(f(1753.2468, 0), "1753")
eq(f(0/0, 3), "unknown")
assert(not pcall(f, 1, 18), "18 decimals accepted")
assert(not pcall(f, "x"), "a word accepted")
LUA
finish
