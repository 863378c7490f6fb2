# sweep and Ctrl-C: a long sweep stops on SIGINT, keeps the steps finished
# in order and says where it stopped; the model is unchanged, the sweep is
# kept with those rows (export sweep writes them), and the workbench goes
# on.  The SIGINT comes from the tests' hook (man/guide/contributing.md: the tests' hooks)
# at the sweep's 3rd poll, after 3 chunks of 156 steps (one thread), on the
# real signal path: nothing depends on the machine's speed.
. tests/lib.sh
scratch sweep_interrupt
D=$T
printf 'show vehicle\nsweep front.N3 z 600 750 0.015 corner threads=1\nshow hardpoints\nexport sweep %s/s.csv\nshow vehicle\n' "$D" > $D/in
expect_exit 0 env KINESTAT_TEST_INTERRUPT_AT=3 $KS --plain $V < $D/in
unwrap /tmp/ks_out.$$ > $D/out # (the record's texts on one line)
grep -Eq '^interrupted +at front\.N3 z = 607\.02 mm, after 468 of 10001 steps \(Ctrl-C\): the rows are the finished ones$' $D/out \
  || fail "not interrupted at 607.02 mm after 468 steps: $(grep -A1 interrupted $D/out) $(err)"
grep -Eq '^    N3 +1401\.5000 +420\.0000 +672\.0000 +mm' $D/out || fail "N3 moved: $(grep N3 $D/out | head -2)"
[ "$(grep -c '^mass' $D/out)" = 2 ] || fail "the workbench did not go on after the interruption"
[ "$(wc -l < $D/s.csv)" = 469 ] || fail "export sweep: $(wc -l < $D/s.csv 2>&1) lines for the 468 steps kept"
sed -n 2p $D/s.csv | grep -q '^600,' || fail "export sweep: the first row is not z = 600: $(sed -n 2p $D/s.csv)"
tail -n 1 $D/s.csv | grep -q '^607\.005,' || fail "export sweep: the last row is not z = 607.005: $(tail -n 1 $D/s.csv)"
finish
