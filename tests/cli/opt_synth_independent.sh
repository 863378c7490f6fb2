# opt points=... targets=...: a target that none of the chosen coordinates can
# move (the rear roll centre by the front tie rod's inner joint) is said so
# in the table and in the JSON record, not only missed; the point stays, and
# the rear roll centre, read with geometry on the model with N7 moved 10 mm
# by set, is the same to the bit.
. tests/lib.sh
scratch opt_synth_independent

expect_exit 0 "$KS" -v "$V" -e 'opt points=front.N7.z targets=rc_height_rear=100'
expect_out_match '^targets no chosen point moves +rc_height_rear does not depend on front\.N7\.z$'
expect_out_match '^ +front\.N7 +z 332\.0000 332\.0000 0\.0000 '
expect_out_match '^targets missed \(the largest deviation\) rc_height_rear by 7\.835 mm$'
expect_out_match '^each target.s gradient +rc_height_rear none \(no chosen point moves it\)$'
expect_exit 0 "$KS" --json -v "$V" -e 'opt points=front.N7.z targets=rc_height_rear=100'
expect_out_match '"independent":"rc_height_rear does not depend on front\.N7\.z"'
expect_out_match '"gradient":"none \(no chosen point moves it\)"'
# independently: geometry of the rear axle with N7 moved up and down
g0=$("$KS" -v "$V" --json -e 'geometry rear' | grep -o '"roll_centre_height_mm":[-0-9.e]*')
g1=$("$KS" -v "$V" --json -e 'set front.N7 dz=10' -e 'geometry rear' | tail -1 | grep -o '"roll_centre_height_mm":[-0-9.e]*')
g2=$("$KS" -v "$V" --json -e 'set front.N7 dz=-10' -e 'geometry rear' | tail -1 | grep -o '"roll_centre_height_mm":[-0-9.e]*')
[ -n "$g0" ] && [ "$g0" = "$g1" ] && [ "$g0" = "$g2" ] || fail "the rear roll centre moves with N7: $g0 $g1 $g2"
# a target the point moves is not called independent
expect_exit 0 "$KS" -v "$V" -e 'opt points=front.N7.z targets=bump_steer_FL=0'
grep -q 'does not depend' /tmp/ks_out.$$ && fail "bump_steer_FL called independent of front.N7.z"
finish
