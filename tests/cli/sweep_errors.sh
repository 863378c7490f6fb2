# sweep's messages: a range whose width overflows is "too large" (not "STEP
# must not be zero"), a zero STEP is zero, too many steps are counted
# readably, and a failure at one step names the step once.
. tests/lib.sh
bad() { # bad REGEX COMMAND...
  pat=$1; shift
  expect_exit 1 $KS -v $V "$@"
  expect_err_match "$pat"
}
bad 'sweep: the range from -1e\+308 to 1e\+308 is too large' -e 'sweep ay -1e308 1e308 1e307'
grep -q 'must not be zero' /tmp/ks_err.$$ && fail "an overflowing range is called a zero STEP: $(err)"
bad 'sweep: the range from -1e\+308 to 1e\+308 is too large' -e 'sweep front.N3 z -1e308 1e308 1'
bad 'sweep: STEP must not be zero' -e 'sweep ay 0 1 0'
bad 'sweep: more than 10\^15 steps from 0 to 1 by 1e-300; at most 10001' -e 'sweep ay 0 1 1e-300'
bad 'sweep: 20001 steps from 600 to 800 by 0.01; at most 10001' -e 'sweep front.N3 z 600 800 0.01'
bad 'sweep: STEP -1 goes away from 0 to 1' -e 'sweep ay 0 1 -1'
# a failing step: "at AY = ..." once, with the iteration; the rows before it
# are kept (what was computed is not lost), in the record and for plot sweep / export sweep
expect_exit 0 $KS -v $V --json -e 'sweep ay 0 1e308 1e307' -e 'export sweep /dev/stdout'
expect_out_match '"complete":false,"stopped":"at AY = 1e\+307 m/s\^2: iteration 0: the load is too large[^"]*; the 1 row before it is kept"'
[ "$(grep -o 'at AY = 1e+307' /tmp/ks_out.$$ | wc -l)" = 1 ] || fail "the AY is named more than once: $(out)"
expect_out_match '^0,0,0,0,0,0,0,0,2433\.502037,2433\.502037,2469\.822963,2469\.822963,0$'
# (a gradient needs two rows: one kept before the failure gives none, never NaN)
bad '^kinestat: export gradient: no gradient of the one AY before the failing step: at AY = 1e\+307 m/s\^2: iteration 0:' \
  -e 'export gradient 0 1e308 1e307 /dev/stdout'
expect_exit 0 $KS -v $V -e "export gradient 0 30 2 /dev/stdout"
expect_out_match '^ay,roll_deg,pitch_deg$'
# the first step failing: no rows, an error
bad '^kinestat: plot: at AY = 1e\+307 m/s\^2: iteration 0:' -e 'plot gradient 1e307 1e308 1e307'
# a point sweep names the coordinate, and the AY where the cornering fails
bad '^kinestat: sweep: at front.N3 z = 600 mm: the stiffness matrix is singular' \
  -e 'spring FL off' -e 'spring FR off' -e 'sweep front.N3 z 600 610 5'
finish
