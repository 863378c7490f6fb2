# save writes each number as the shortest text that reads back as the same
# double, and the numbers it writes are the decimals the user and the files
# gave, not their binary sums: the Chrono vehicle imported with
# tyre_radius=333.3 has its rear spring seat N1 at -89.1 mm (MultiLink.json's
# "Location Link" z, -0.0891 m) + 333.3 = 244.2 mm up (it was saved as
# 244.20000000000002); set front.N1 dz=+0.1 then dz=+0.2 on z = 205 is 205.3 (it
# was 205.29999999999998), both in a file save writes anew and in a file
# written by hand, whose numbers save rewrites in place; every saved file
# loads back to the live model exactly.
. tests/lib.sh
scratch save_decimal
D=tests/data/chrono
long='[0-9]\.[0-9]{12,}|[0-9]{13,}'
# the import, saved anew
expect_exit 0 "$KS" -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=333.3" -e "save $T/imported.lua" \
  --json -e 'show hardpoints'
out | tail -1 > "$T/live.json"
grep -Eq "$long" "$T/imported.lua" && fail "a long number in the saved import: $(grep -E "$long" "$T/imported.lua" | head -3)"
grep -q '^    N1 = {-1256\.2, 796\.6, 244\.2},$' "$T/imported.lua" || fail "the rear N1: $(grep 'N1 =' "$T/imported.lua")"
grep -q '^    N13 = {-1031\.5, 552, 321\.2},$' "$T/imported.lua" || fail "the rear N13 (-0.0121 m + 333.3): $(grep 'N13 =' "$T/imported.lua")"
# (the front: its wheel centre, "Spindle" "COM", at z = -26 mm, so raised
# by 26 + 333.3 = 359.3 mm; its N8 at -124 mm)
grep -q '^    N8 = {1359\.5, 736\.7, 235\.3},$' "$T/imported.lua" || fail "the front N8 (-124 + 359.3): $(grep 'N8 =' "$T/imported.lua")"
expect_exit 0 "$KS" -v "$T/imported.lua" --json -e 'show hardpoints'
out | tail -1 | cmp -s - "$T/live.json" || fail "the saved import does not load back to the live model"
# the JSON of the import itself: the placed offsets as decimals
expect_exit 0 "$KS" --json -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=333.3"
out | grep -q '"offset":\[-1340,0,333\.3\]' || fail "the rear offset: $(out | grep -o '"offset":[^]]*]' | tail -1)"
# relative moves, saved anew (force: the paper's file is written by hand)
cp vehicles/zhou2020.lua "$T/paper.lua"
expect_exit 0 "$KS" -v "$T/paper.lua" -e 'set front.N1 dz=+0.1' -e 'set front.N1 dz=+0.2' -e 'set front.N3 dx=+0.1' \
  -e 'set rear.N1 dz=-210.8' -e "save $T/anew.lua force" --json -e 'show hardpoints'
out | tail -1 > "$T/moved.json"
grep -q '^    N1 = {1340, 650, 205\.3},$' "$T/anew.lua" || fail "FL N1 after +0.1 +0.2: $(grep 'N1 =' "$T/anew.lua" | head -1)"
grep -q '^    N3 = {1401\.6, 420, 672},$' "$T/anew.lua" || fail "FL N3 after dx=+0.1: $(grep 'N3 =' "$T/anew.lua" | head -1)"
grep -q '^    N1 = {-1256\.2, 796\.6, 0\.1},$' "$T/anew.lua" || fail "RL N1 210.9 - 210.8: $(grep 'N1 = {-' "$T/anew.lua" | head -1)"
grep -Eq "$long" "$T/anew.lua" && fail "a long number in the saved file: $(grep -E "$long" "$T/anew.lua" | head -3)"
expect_exit 0 "$KS" -v "$T/anew.lua" --json -e 'show hardpoints'
out | tail -1 | cmp -s - "$T/moved.json" || fail "the file saved anew does not load back to the live model"
# the same moves in the file written by hand: its numbers rewritten in place
expect_exit 0 "$KS" -v "$T/paper.lua" -e 'set front.N1 dz=+0.1' -e 'set front.N1 dz=+0.2' -e 'set front.N3 dx=+0.1' \
  -e 'set rear.N1 dz=-210.8' -e "save $T/paper.lua"
grep -q '^    N1 = {1340, 650, 205\.3}, ' "$T/paper.lua" || fail "the patched FL N1: $(grep -n 'N1 = {1340' "$T/paper.lua")"
grep -q 'N1 = {-1256\.2, 796\.6, 0\.1}, N3 = {-1492, 465, 782\.9},' "$T/paper.lua" || fail "the patched RL N1: $(grep -n 'N1 = {-' "$T/paper.lua")"
grep -q -- '-- strut, lower joint (carrier side)' "$T/paper.lua" || fail "the patched file lost its comments"
grep -Eq "$long" "$T/paper.lua" && fail "a long number in the patched file: $(grep -E "$long" "$T/paper.lua" | head -3)"
expect_exit 0 "$KS" -v "$T/paper.lua" --json -e 'show hardpoints'
out | tail -1 | cmp -s - "$T/moved.json" || fail "the patched file does not load back to the live model"
finish
