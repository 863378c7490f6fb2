# Bad input for a MacPherson strut, as for the other types: a top
# mount on the strut's lower point, an axis that cannot reach (a rack beyond
# the linkage's reach, a kingpin axis N8 -> N3 nearly parallel to the
# ground), a rank below five (a tie rod through the top mount normal to the
# strut), a key of the wrong type (in a vehicle file and in a Chrono file):
# one message naming the file, the corner and the point, exit status 1, and
# the live model unchanged (line mode goes on after a refused line).
. tests/lib.sh
scratch macpherson_bad
M=vehicles/macpherson.lua
# variant NAME FROM TO: vehicles/macpherson.lua with one text replaced
variant() { sed "s/$2/$3/" $M > "$T/$1.lua"; cmp -s $M "$T/$1.lua" && fail "variant $1: '$2' not found"; }
front=$(line_of $M 'front = macpherson \{')
N3=$(line_of $M '^ +N3 = ')   # the message names the line of the hardpoint at fault

variant mount 'N3 = {1320, 600, 760},' 'N3 = {1350, 650, 420},'
variant rank 'N6 = {1220, 702.5, 336.8},' 'N6 = {1270, 630, 760},'
sed -i 's/N7 = {1185, 370, 332},/N7 = {1395, 555, 760},/' "$T/rank.lua"
variant kingpin 'N3 = {1320, 600, 760},' 'N3 = {1000, 600, 230},'
variant rack 'contact = {1360, 770, 0}, spring = 30,' 'contact = {1360, 770, 0}, spring = 30, rack = 120,'
variant type_word 'N3 = {1320, 600, 760},' 'N3 = "top",'
variant type_coord 'N3 = {1320, 600, 760},' 'N3 = {1320, "600", 760},'

refused() { # refused NAME REGEX
  expect_exit 1 "$KSABS" -v "$T/$1.lua" -e 'show vehicle'
  expect_err_match "$2"
  [ "$(err | wc -l)" = 1 ] || fail "$1: more than one line: $(err)"
  [ -s /tmp/ks_out.$$ ] && fail "$1: the refused file printed: $(out | head -c 200)"
}
refused mount "^kinestat: $T/mount\.lua:$(line_of $T/mount.lua " N1 ="): front corner FL: joints N1 and N3 coincide: the top mount \(N3\) sits on the strut's lower point \(N1\), so the strut's axis N1 -> N3 is undefined$"
refused rank "^kinestat: $T/rank\.lua:$front: front corner FL: singular linkage: the constraint wrenches have rank 4, not 5: the wheel has 2 degrees of freedom, not 1 \(dependent lines: N6-N7, strut N1-N3 at N3 \(1\), strut N1-N3 at N3 \(2\)\)$"
refused kingpin "^kinestat: $T/kingpin\.lua:$N3: front corner FL: N3: the kingpin axis N8-N3 is 85\.8 deg from the vertical, nearly parallel to the ground \(at most 80 deg\)"
refused rack "^kinestat: $T/rack\.lua:$(line_of $T/rack.lua "rack ="): front corner F[LR]: rack travel 120 mm: beyond the linkage's reach, which ends at 97\.97 mm: link N6-N7 locks the linkage there$"
refused type_word "^kinestat: $T/type_word\.lua:$N3: front corner FL: N3: expected \{x, y, z\} in mm, got string$"
refused type_coord "^kinestat: $T/type_coord\.lua:$N3: front corner FL: N3: coordinate y is string, not a number$"

# a Chrono MacPherson file with a point of the wrong type: the file, the corners, the key and the point
sed 's/"Location Upright":         \[-0.0405, 0.7367, -0.124\]/"Location Upright": [-0.0405, "0.7367", -0.124]/' \
  tests/data/chrono/MacPhersonStrut.json > "$T/type.json"
cmp -s tests/data/chrono/MacPhersonStrut.json "$T/type.json" && fail "type.json: the point not replaced"
expect_exit 1 "$KSABS" -v $M -e "import chrono $T/type.json axle=front"
expect_err_match "^kinestat: $T/type\.json: front corners FL and FR: \"Control Arm\"\.\"Location Upright\": coordinate y is a string, not a number \(the lower ball joint N8\)$"

# the live model unchanged: each file refused by load, each point refused by set
printf '%s\n' 'show hardpoints' "load $T/mount.lua" "load $T/rank.lua" "load $T/kingpin.lua" "load $T/rack.lua" \
  "load $T/type_word.lua" "load $T/type_coord.lua" "import chrono $T/type.json axle=front" 'set FL.top_mount 1350 650 420' \
  'set front.N1 1320 600 760' 'set front.N3 1000 600 230' 'show hardpoints' 'show vehicle' |
  "$KSABS" --json $M > "$T/lines" 2> "$T/lines.err"
[ $? = 1 ] || fail "line mode: exit status is not 1 after refused lines"
[ "$(wc -l < "$T/lines")" = 3 ] || fail "line mode: $(wc -l < "$T/lines") records, want 3"
[ "$(sed -n 1p "$T/lines")" = "$(sed -n 2p "$T/lines")" ] || fail "a refusal changed the hardpoints"
sed -n 3p "$T/lines" | grep -q "\"file\":\"$M\",.*\"undo\":0," || fail "a refusal changed the model or its undo: $(sed -n 3p "$T/lines")"
[ "$(wc -l < "$T/lines.err")" = 10 ] || fail "ten refusals, one line each: $(cat "$T/lines.err")"
grep -q "^kinestat: set FL.top_mount: front corner FL: joints N1 and N3 coincide: the top mount (N3) sits on the strut's lower point (N1)" "$T/lines.err" ||
  fail "set FL.top_mount: $(grep 'set FL' "$T/lines.err")"
grep -q "^kinestat: set front.N3: front corner FL: N3: the kingpin axis N8-N3 is 85.8 deg from the vertical" "$T/lines.err" ||
  fail "set front.N3: $(grep 'set front.N3' "$T/lines.err")"
grep -q "nan\|NaN" "$T/lines" "$T/lines.err" && fail "a NaN in the output"
finish
