# The rocker, the heave spring and the universal joint of a spring on a link
# in the workbench: show hardpoints gives them under the names set takes
# (front.rocker.rod1 .. spring2, front.heave_spring.rate, .left, .right,
# RL.ujoint.chassis, .link), set moves them (an axle's right rocker
# mirrored, the heave spring the axle's as the file gives it) and undo takes
# it back, a point that makes the rocker or the spring impossible is refused
# naming it with the live model unchanged, and save writes them: into a
# hand-written file in place (its comments kept), and to a new file, each
# loading to the same figures to the bit.
. tests/lib.sh
scratch rocker_set
R=tests/data/zhou2020_rockers.lua

expect_exit 0 $KS -v $R -e 'show hardpoints'
expect_out_match '^    rocker\.rod_on +lower_arm$'
expect_out_match '^    rocker\.rod1 +1350\.0000 +700\.0000 +215\.0000  mm$'
expect_out_match '^    rocker\.rod2 +1350\.0000 +440\.0000 +640\.0000  mm$'
expect_out_match '^    rocker\.axis1 +1300\.0000 +380\.0000 +600\.0000  mm$'
expect_out_match '^    rocker\.axis2 +1400\.0000 +380\.0000 +600\.0000  mm$'
expect_out_match '^    rocker\.spring1 +1350\.0000 +400\.0000 +680\.0000  mm$'
expect_out_match '^    rocker\.spring2 +1350\.0000 +150\.0000 +700\.0000  mm$'
expect_out_match '^    rocker\.spring2 +1350\.0000 +-150\.0000 +700\.0000  mm$'   # FR, the mirror
expect_out_match '^    heave_spring\.rate +50\.0000  N/mm$'
expect_out_match '^    heave_spring\.left +1350\.0000 +380\.0000 +650\.0000  mm$'
expect_out_match '^    heave_spring\.right +1350\.0000 +-380\.0000 +650\.0000  mm$'
[ "$(out | grep -c 'heave_spring\.right  ')" = 2 ] || fail "both front corners hold the axle's heave spring"
[ "$(out | grep -c 'rocker\.rod1')" = 2 ] || fail "the rear has no rocker: two rows of rocker.rod1, not $(out | grep -c 'rocker\.rod1')"
expect_exit 0 $KS -v $R --json -e 'show hardpoints'
expect_out_match '"FL":\{[^}]*"rocker\.rod1":\[1350,700,215\],"rocker\.rod2":\[1350,440,640\]'
expect_out_match '"FR":\{[^}]*"rocker\.axis1":\[1300,-380,600\]'
expect_out_match '"heave_spring\.rate":50,"heave_spring\.left":\[1350,380,650\],"heave_spring\.right":\[1350,-380,650\]'

# set moves each (the right rocker mirrored), undo takes it back
expect_exit 0 $KS -v $R -e 'set front.rocker.rod1 1350 700 220' -e 'show hardpoints' -e undo -e 'show hardpoints'
expect_out_match '^    rocker\.rod1 +1350\.0000 +-700\.0000 +220\.0000  mm$'
[ "$(out | grep -c 'rocker\.rod1 .*215\.0000')" = 2 ] || fail "undo did not put rocker.rod1 back on both corners"
expect_exit 0 $KS -v $R -e 'set FL.rocker.axis2 1400 381 600' -e 'set front.rocker.spring2 1350 160 700' \
  -e 'set front.heave_spring.rate 60' -e 'set FL.heave_spring.right 1350 -380 640' -e 'show hardpoints'
expect_out_match '^    rocker\.axis2 +1400\.0000 +381\.0000 +600\.0000  mm$'
expect_out_match '^    rocker\.axis2 +1400\.0000 +-380\.0000 +600\.0000  mm$'   # FR kept: only FL was named
expect_out_match '^    rocker\.spring2 +1350\.0000 +-160\.0000 +700\.0000  mm$'
[ "$(out | grep -Ec 'heave_spring\.rate +60\.0000')" = 2 ] || fail "the heave spring's rate is the axle's"
[ "$(out | grep -Ec 'heave_spring\.right +1350\.0000 +-380\.0000 +640\.0000')" = 2 ] ||
  fail "a corner's heave spring point is the axle's, not mirrored"
# the new rate works in the stiffness: brake 5's pitch lessens further
expect_exit 0 $KS -v $R --json -e 'brake 5' -e 'set front.heave_spring.rate 100' -e 'brake 5'
p50=$(out | sed -n 1p | grep -o '"pitch_deg":[^,]*' | head -1 | sed 's/.*://')
p100=$(out | sed -n 3p | grep -o '"pitch_deg":[^,]*' | head -1 | sed 's/.*://')
awk -v a="$p50" -v b="$p100" 'BEGIN { exit !(a > 0.689 && a < 0.6895 && b < a - 0.05) }' ||
  fail "brake 5 pitch with the heave spring at 50 and 100 N/mm: $p50, $p100"

# refused, naming the point, the model unchanged
V=$R
expect_refused '^kinestat: set front: rocker\.spring2: front corner FL: rocker\.spring: the spring has zero length' \
  -e 'set front.rocker.spring2 1350 400 680'
expect_refused '^kinestat: set FL: rocker\.rod2: front corner FL: rocker\.rod: the rocker.s point \(1350, 380, 600\) lies on the rocker.s axis' \
  -e 'set FL.rocker.rod2 1350 380 600'
expect_refused '^kinestat: set front: rocker\.axis2: front corner FL: rocker\.axis' -e 'set front.rocker.axis2 1300 380 600'
expect_refused '^kinestat: set front: front axle: heave_spring\.left: the point \(1350, 380, 600\) lies on FL.s rocker axis' \
  -e 'set front.heave_spring.left 1350 380 600'
expect_refused '^kinestat: set front: heave_spring\.rate: 0 N/mm is not a rate > 0' -e 'set front.heave_spring.rate 0'
expect_refused '^kinestat: set rear: rocker\.rod1: rear corner RL has no rocker$' -e 'set rear.rocker.rod1 1 2 3'
expect_refused '^kinestat: set RL: heave_spring\.rate: the rear axle has no heave spring' -e 'set RL.heave_spring.rate 50'
expect_refused '^kinestat: set front: ujoint\.link: front corner FL has no link that carries its spring' -e 'set front.ujoint.link 0 0 1'
# the live model after a refusal, in the workbench
printf 'set front.rocker.spring2 1350 400 680\nshow hardpoints\n' | $KS -v $R > "$T/after" 2>&1
grep -Eq '^    rocker\.spring2 +1350\.0000 +150\.0000 +700\.0000  mm$' "$T/after" ||
  fail "a refused set changed the model: $(grep spring2 "$T/after")"

# save: into the hand-written file in place (comments kept), and to a new file
cp $R "$T/hand.lua"
cmds="-e 'set front.rocker.rod1 1350 700 215.5' -e 'set front.rocker.axis2 1400 381 600' -e 'set front.heave_spring.rate 60' -e 'set front.heave_spring.right 1350 -380 640' -e 'set front.antiroll_bar.rate 12'"
eval "expect_exit 0 $KS -v $T/hand.lua $cmds -e 'corner 3 check' --json"
out | tail -n 1 > "$T/live.json"
eval "expect_exit 0 $KS -v $T/hand.lua $cmds -e 'save $T/hand.lua' -e 'save $T/new.lua'"
expect_out_match 'numbers rewritten in place'
grep -q '^-- The paper.s vehicle' "$T/hand.lua" || fail "save lost the hand-written file's comments"
grep -q 'rod = { {1350, 700, 215.5}, {1350, 440, 640} }' "$T/hand.lua" || fail "save: rocker.rod1 not rewritten in place"
grep -q 'heave_spring = { rate = 60, left = {1350, 380, 650}, right = {1350, -380, 640} }' "$T/hand.lua" ||
  fail "save: the heave spring not rewritten in place"
for f in hand new; do
  expect_exit 0 $KS -v "$T/$f.lua" -e 'corner 3 check' --json
  out | tail -n 1 > "$T/$f.json"
  cmp -s "$T/live.json" "$T/$f.json" || fail "save to $f.lua then load: corner 3 check differs from the live model's"
done
expect_exit 0 $KS -v "$T/new.lua" -e 'show hardpoints'
expect_out_match '^    rocker\.axis2 +1400\.0000 +-381\.0000 +600\.0000  mm$'
# one corner's rocker moved: the file gives the axle's, so in place FR (as it
# was) is written in as a corner of its own; to a new file it is written anew
cp $R "$T/hand2.lua"
expect_exit 0 $KS -v "$T/hand2.lua" -e 'set FL.rocker.axis2 1400 381 600' -e 'corner 3' -e "save $T/new2.lua" \
  -e "save $T/hand2.lua" --json
out | sed -n 2p > "$T/live2.json"
grep -q '^  FR = double_wishbone {$' "$T/hand2.lua" || fail "FL's rocker alone moved: FR not written in as a corner of its own"
for f in new2 hand2; do
  expect_exit 0 $KS -v "$T/$f.lua" -e 'corner 3' --json
  out | sed -n 1p > "$T/out2.json"
  cmp -s "$T/live2.json" "$T/out2.json" || fail "FL's rocker alone moved: save to $f.lua then load changed corner 3"
done

# a spring on a link: its universal joint's axes, set and saved
sed 's/^  rear = multilink {$/  rear = multilink { spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },/' \
  vehicles/zhou2020.lua > "$T/link.lua"
expect_exit 0 $KS -v "$T/link.lua" -e 'show hardpoints'
expect_out_match '^    spring_link +N12$'
expect_out_match '^    ujoint\.chassis +-0\.5400 +0\.8400 +0\.0000$'
expect_out_match '^    ujoint\.chassis +-0\.5400 +-0\.8400 +0\.0000$'
expect_exit 0 $KS -v "$T/link.lua" -e 'set rear.ujoint.link 0.084 0.054 1' -e "save $T/link2.lua" -e 'show corners' --json
out | tail -n 1 > "$T/l1.json"
grep -q 'link = {0.084, 0.054, 1}' "$T/link2.lua" || fail "save: the universal joint's link axis not written: $(grep ujoint "$T/link2.lua")"
expect_exit 0 $KS -v "$T/link2.lua" -e 'show corners' --json
out | tail -n 1 > "$T/l2.json"
cmp -s "$T/l1.json" "$T/l2.json" || fail "the moved universal joint: save then load changed show corners"
finish
