# A spring through a rocker in a vehicle file: the paper's front with the
# pushrod rocker of the rocker guide (its figures in geometry and travel:
# motion ratio 0.8691 / 0.8083 / 0.9290, rocker 0.61222 deg/mm, angle
# -15.2230 / +15.6868 deg, spring 250.799 / 271.757 / 228.302 mm), show
# corners saying the strut is not the spring, save writing the rocker back
# to the same vehicle, the Formula Student car loading; bad rockers refused
# with one message naming the file, the line and the field, the live model
# unchanged.
. tests/lib.sh
scratch rocker
R="$T/rocker.lua"
sed 's|^    spring_on = "carrier",|&\
    rocker = { rod_on = "lower_arm", rod = { {1350, 700, 215}, {1350, 440, 640} },\
               axis = { {1300, 380, 600}, {1400, 380, 600} },\
               spring = { {1350, 400, 680}, {1350, 150, 700} } },|' $V > "$R"
cmp -s $V "$R" && fail "the rocker not inserted"

expect_exit 0 $KS -v "$R" --json -e 'geometry FL'
expect_out_match '"motion_ratio":0\.8691[0-9]*,'
expect_out_match '"rocker_deg_per_mm":0\.61222[0-9]*,'
expect_out_match '"rocker_angle_deg":0,'
expect_out_match '"spring_length_mm":250\.79(8[5-9]|9[0-4])[0-9]*,'
expect_out_match '"spring_on":"rocker"'
expect_out_match '"rocker_rod_on":"lower_arm"'

expect_exit 0 $KS -v "$R" -e 'travel FL -25 25 25'
expect_out_match '^ +-25\.0000 +0\.8083 '
expect_out_match '^ +25\.0000 +0\.9290 '
expect_out_match '^ travel_mm rocker_deg_per_mm rocker_angle_deg spring_length_mm$'
expect_out_match '^ +-25\.0000 +0\.6116 +-15\.2230 +271\.7568$'
expect_out_match '^ +0\.0000 +0\.6122 +0\.0000 +250\.7987$'
expect_out_match '^ +25\.0000 +0\.6491 +15\.6868 +228\.3020$'
# a vehicle without rockers gets no rocker columns
expect_exit 0 $KS -v $V -e 'travel FL -25 25 25'
out | grep -q rocker && fail "travel of a vehicle without rockers shows rocker columns"

# show corners: the rocker's spring, not the strut
expect_exit 0 $KS -v "$R" -e 'show corners'
expect_out_match '^  spring acts through +rocker +rocker +strut +strut$'
expect_out_match '^  spring length \(mm\) +250\.7987 +250\.7987 +701\.9574 +701\.9574$'

# save writes the rocker; the saved file is the same vehicle (the same figures)
expect_exit 0 $KS -v "$R" -e "save $T/saved.lua force"
grep -q 'rod_on = "lower_arm"' "$T/saved.lua" || fail "save: no rocker in $(cat "$T/saved.lua")"
expect_exit 0 $KS -v "$T/saved.lua" --json -e 'geometry FL'
expect_out_match '"rocker_deg_per_mm":0\.61222[0-9]*,'
expect_out_match '"spring_length_mm":250\.79(8[5-9]|9[0-4])[0-9]*,'

# the Formula Student car: pushrods in front, pullrods at the rear
expect_exit 0 $KS -v vehicles/fs_pushrod.lua -e 'geometry'
expect_out_match '^  rocker.s rod on +lower_arm +lower_arm +upper_arm +upper_arm$'

# bad rockers: one line naming the file, the line and the field; exit 1
variant() { sed "s/$2/$3/" "$R" > "$T/$1.lua"; cmp -s "$R" "$T/$1.lua" && fail "variant $1: '$2' not found"; }
variant zero_rod '{1350, 440, 640} }' '{1350, 700, 215} }'
variant axis '{1400, 380, 600} }' '{1300, 380, 600} }'
variant on_axis 'spring = { {1350, 400, 680}' 'spring = { {1380, 380, 600}'
variant member 'rod_on = "lower_arm"' 'rod_on = "hub"'
variant field 'rod_on = "lower_arm",' 'rod_on = "lower_arm", pivot = 1,'
rl=$(line_of "$R" 'rocker = ')
refused() { # refused NAME LINE REGEX
  expect_exit 1 $KS -v "$T/$1.lua" -e 'show vehicle'
  expect_err_match "^kinestat: $T/$1\.lua:$2: front corner FL: $3"
  [ "$(err | wc -l)" = 1 ] || fail "$1: more than one line: $(err)"
}
refused zero_rod $rl 'rocker\.rod: the rod has zero length'
refused axis $((rl + 1)) 'rocker\.axis: its two points coincide'
refused on_axis $((rl + 2)) "rocker\.spring: the rocker's point \(1380, 380, 600\) lies on the rocker's axis"
refused member $rl "rocker\.rod_on: 'hub' is not a member of a double_wishbone the rod can sit on \(accepted: lower_arm, upper_arm, carrier\)"
refused field $rl "rocker: unknown field 'pivot' \(rod_on, rod, axis, spring\)"

# in line mode a refused load keeps the live model (the rocker's figures stay)
printf 'load %s\ngeometry FL\n' "$T/zero_rod.lua" | $KS -v "$R" --plain > "$T/lines" 2> "$T/lines.err"
grep -q 'rocker.rod: the rod has zero length' "$T/lines.err" || fail "line mode: $(cat "$T/lines.err")"
grep -Eq '^ +rocker rate +0\.6122 +deg/mm' "$T/lines" || fail "line mode: the model changed: $(grep rocker "$T/lines")"
# an anti-roll bar driven by the rockers (its drop link on a rocker point)
# and a heave spring between the two front rockers: corner 3's roll (the
# bar 1.7423 deg, with the heave spring 1.7295; 3.1161 without either, the
# unit test holds each against an independent closure), the exact check
# agreeing, brake 5's pitch 1.0038 -> 0.6894 deg with the heave spring,
# save writing both back
B="$T/bar.lua"
sed 's|^    spring_on = "carrier",|&\
    rocker = { rod_on = "lower_arm", rod = { {1350, 700, 215}, {1350, 440, 640} },\
               axis = { {1300, 380, 600}, {1400, 380, 600} },\
               spring = { {1350, 400, 680}, {1350, 150, 700} } },\
    antiroll_bar = { pivot = {1250, 430, 500}, arm = {1350, 430, 500}, link = {1350, 430, 600}, rate = 10,\
                     link_on = "rocker" },\
    heave_spring = { rate = 50, left = {1350, 380, 650}, right = {1350, -380, 650} },|' $V > "$B"
grep -v heave_spring "$B" > "$T/bar_only.lua"
expect_exit 0 $KS -v "$T/bar_only.lua" -e 'corner 3' -e 'corner 3 check'
expect_out_match '^roll +1\.7423 +deg$'
expect_out_match '^  roll +1\.7423 +deg$'
expect_out_match '^  anti-roll bar +676\.945[0-9] +0\.0000 +N m/deg$'
expect_exit 0 $KS -v "$B" -e 'corner 3' -e 'corner 3 check'
expect_out_match '^roll +1\.7295 +deg$'
expect_out_match '^  roll +1\.7295 +deg$'
expect_exit 0 $KS -v "$B" -e 'brake 5'
expect_out_match '^pitch +0\.6894 +deg$'
expect_exit 0 $KS -v "$B" -e "save $T/bar_saved.lua force"
grep -q 'link_on = "rocker"' "$T/bar_saved.lua" || fail "save: no bar on the rocker"
grep -q 'heave_spring = { rate = 50, left = {1350, 380, 650}, right = {1350, -380, 650} }' "$T/bar_saved.lua" ||
  fail "save: no heave spring in $(cat "$T/bar_saved.lua")"
expect_exit 0 $KS -v "$T/bar_saved.lua" -e 'corner 3'
expect_out_match '^roll +1\.7295 +deg$'
# the heave spring in corner's record: its length change and force
# (compression +) against its length computed here from the two rockers'
# angles the record gives (each point turned about its rocker's axis, +X
# through (1300, +-380, 600)), the force its rate times the shortening; the
# left angle also closes FL's rocker spring to its length change in the
# record; show corners gives the axle's rate, none on the rear
expect_exit 0 $KS -v "$B" --json -e 'corner 3'
j=$(out)
jnum() { printf '%s\n' "$j" | grep -o "\"$1\":[^,}]*" | head -n 1 | sed 's/.*://'; }
awk -v tl="$(jnum rocker_angle_left_deg)" -v tr="$(jnum rocker_angle_right_deg)" -v dl="$(jnum length_change_mm)" \
    -v hl="$(printf '%s\n' "$j" | grep -o '"heave_springs":{"front":{[^}]*}' | grep -o '"length_change_mm":[^,]*' | sed 's/.*://')" \
    -v hf="$(printf '%s\n' "$j" | grep -o '"heave_springs":{"front":{[^}]*}' | grep -o '"force_N":[^,]*' | sed 's/.*://')" 'BEGIN {
  d = atan2(0, -1) / 180; a = tl * d; b = tr * d
  yl = 380 - 50 * sin(a); zl = 600 + 50 * cos(a); yr = -380 - 50 * sin(b); zr = 600 + 50 * cos(b)
  len = sqrt((yl - yr) ^ 2 + (zl - zr) ^ 2) - 760
  qy = 380 + 20 * cos(a) - 80 * sin(a); qz = 600 + 20 * sin(a) + 80 * cos(a)
  sl = sqrt((qy - 150) ^ 2 + (qz - 700) ^ 2) - sqrt(250 ^ 2 + 20 ^ 2 + 0)
  if (tl == "" || tr == "" || hl == "" || hf == "") { print "no heave spring in the record"; exit 1 }
  if (tl > -15 || tl < -16 || tr > -13 || tr < -14) { print "rocker angles " tl ", " tr; exit 1 }
  if (len - hl > 1e-6 || hl - len > 1e-6) { print "heave length change " hl ", from the angles " len; exit 1 }
  if (hf + 50 * len > 1e-4 || -hf - 50 * len > 1e-4) { print "heave force " hf ", 50 N/mm times " len; exit 1 }
  if (sl - dl > 1e-6 || dl - sl > 1e-6) { print "FL spring " dl ", from the left angle " sl; exit 1 }
}' || fail "corner 3's heave spring: $(printf '%s\n' "$j" | grep -o '"heave_springs":{[^}]*}')"
expect_exit 0 $KS -v "$B" -e 'corner 3'
expect_out_match '^    length change +1\.458[0-9] +mm$'
expect_out_match '^    force \(compression > 0\) +-72\.91[0-9]{2} +N$'
expect_exit 0 $KS -v "$B" -e 'show corners'
expect_out_match '^  heave spring \(N/mm\) +50\.0000 +50\.0000 +none +none$'
expect_exit 0 $KS -v "$T/bar_only.lua" -e 'corner 3' -e 'show corners'
out | grep -q 'heave spring' && fail "a vehicle without a heave spring shows one"
# refused: a bar on a rocker the corner does not have, a heave spring
# without its rate or on an axle without rockers
sed 's|^  rear = multilink {|&\
    antiroll_bar = { pivot = {-1250, 430, 500}, arm = {-1350, 430, 500}, link = {-1350, 430, 600}, rate = 10, link_on = "rocker" },|' $V > "$T/nobar.lua"
expect_exit 1 $KS -v "$T/nobar.lua" -e 'show vehicle'
expect_err_match 'rear corner RL: antiroll_bar\.link_on: "rocker", but this corner has no rocker'
sed 's/heave_spring = { rate = 50, /heave_spring = { /' "$B" > "$T/norate.lua"
expect_exit 1 $KS -v "$T/norate.lua" -e 'show vehicle'
expect_err_match "^kinestat: $T/norate\.lua:$(line_of "$T/norate.lua" 'heave_spring'): front corner FL: heave_spring: missing rate$"
sed 's|^  rear = multilink {|&\
    heave_spring = { rate = 50, left = {-1350, 380, 650}, right = {-1350, -380, 650} },|' $V > "$T/noheave.lua"
expect_exit 1 $KS -v "$T/noheave.lua" -e 'show vehicle'
expect_err_match 'rear axle: heave_spring: RL has no rocker'
# the lateral compliance takes the rocker's spring (toe 0.0858 deg/kN at FL,
# 0.0886 with the spring along N1-N3; unit_rocker_bar holds its row against
# a closure); opt strut refuses a rocker axle, naming it
sed 's|^    spring_on = "carrier",|&\
    bushing = 5000,|; s|^  rear = multilink {|&\
    bushing = 5000,|' "$R" > "$T/bush.lua"
expect_exit 0 $KS -v "$T/bush.lua" -e 'compliance'
expect_out_match '^  toe \(\+ in\) +0\.0858 +0\.0858 +0\.1073 +0\.1073  deg/kN$'
expect_exit 1 $KS -v "$R" -e 'opt strut front'
expect_err_match '^kinestat: opt strut front: front: the spring acts through a rocker, so the strut N1-N3 is not the spring'
finish
