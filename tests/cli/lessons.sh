# The lessons of scripts/lessons run with -s, found by name, from
# any directory and without a terminal (the questions wait for a line that
# never comes), each explaining, changing a hardpoint or a spring, and
# answering with the live figures.
. tests/lib.sh
scratch lessons
export KINESTAT_INIT=
n=0
for f in scripts/lessons/lesson*.lua; do n=$((n + 1)); done
[ "$n" -ge 4 ] && [ "$n" -le 6 ] || fail "$n lessons, want four to six"
# lesson NAME REGEX...: run from another directory by its name; each REGEX in its output
lesson() {
  name=$1; shift
  (cd "$T" && "$KSABS" -s "$name" < /dev/null > "$T/$name.out" 2>&1) || fail "$name: exit status $? ($(tail -3 "$T/$name.out"))"
  grep -q '^Predict: ' "$T/$name.out" || fail "$name asks nothing"
  awk 'length($0) > 78 { bad = 1 } END { exit bad }' "$T/$name.out" || fail "$name: a line wider than 78 columns"
  # (a long line is broken at a word, its rest indented by two: joined back here)
  awk 'NR > 1 && /^  [^ ]/ && prev !~ /^$/ { sub(/^ +/, ""); prev = prev " " $0; next } NR > 1 { print prev } { prev = $0 } END { print prev }' \
    "$T/$name.out" > "$T/$name.joined"
  for re; do grep -Eq -- "$re" "$T/$name.joined" || fail "$name: no /$re/ in: $(tail -5 "$T/$name.joined")"; done
}
lesson lesson1_line_and_twist 'It is 0 \(below 1e-9\)\. The tie rod does no work' \
  "No: the moved line's product with the old S_H is 104\.28 mm/rad" 'is reciprocal again: 0 \(below 1e-9\)'
lesson lesson2_corner_screw 'slides 1071\.08 mm per radian' 'passes 3474 mm from the contact point' \
  'K 22\.7209 N/mm \(was 22\.1871\)' '^-139\.4 mm/rad'
# lesson 2 draws plot screw FL (seen from the front), or says why it cannot
# (no gnuplot), and answers with the five reciprocal products
grep -Eq 'it is 0 for all five \(at most 0\.0000 mm here' "$T/lesson2_corner_screw.joined" ||
  fail "lesson2: no reciprocal products"
if ! grep -q '^(no chart here: ' "$T/lesson2_corner_screw.joined"; then
  for re in 'S_H h = 1071\.08 mm/rad' 's3 N8-N91' 'N92' 'S_H runs 3474 mm from P'; do
    grep -Eq "$re" "$T/lesson2_corner_screw.joined" || fail "lesson2: the chart has no /$re/"
  done
else
  grep -q '^(no chart here: .*gnuplot' "$T/lesson2_corner_screw.joined" || fail "lesson2: no chart, and no gnuplot named"
fi
lesson lesson3_jacobian 'lambda = \(1753\.25, -1753\.25, 0\.00\) N' 'the body rolls 3\.0445 deg' \
  '^Less: 2\.5964 deg' 'roll 5\.8800 deg and pitch -1\.6551 deg'
lesson lesson4_cornering 'Converged after 6 iterations: 3\.0526 deg' 'roll 5\.694 deg and pitch -1\.710 deg'
lesson lesson5_optimisation 'K 22\.1871 -> 29\.1917 N/mm \(\+31\.57 %\)' '^2\.133 deg: 30\.1 % less'
# the file name works too, and the lessons take another vehicle
expect_exit 0 "$KS" -s scripts/lessons/lesson2_corner_screw.lua vehicles/macpherson.lua < /dev/null
expect_out_match 'Lesson 2 - one corner.s screw, on '
finish
