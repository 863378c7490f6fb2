# mc and Ctrl-C: a long mc stops on SIGINT, says so, and keeps the samples
# finished in order: its rows file holds exactly the first K rows of the
# same mc run to K samples, and the workbench goes on.  The SIGINT comes
# from the tests' hook (man/guide/contributing.md: the tests' hooks) at the mc's 5th poll,
# after 5 chunks of 256 samples (one thread), on the real signal path:
# nothing depends on the machine's speed.
. tests/lib.sh
scratch mc_interrupt
D=$T
printf 'show vehicle\nmc 100000 threads=1 seed=3 quantities=roll rows=%s/r.csv\nshow vehicle\n' "$D" > $D/in
expect_exit 0 env KINESTAT_TEST_INTERRUPT_AT=5 $KS --plain $V < $D/in
unwrap /tmp/ks_out.$$ > $D/out # (the record's texts on one line)
grep -Eq '^interrupted +after 1280 of 100000 samples \(Ctrl-C\): the statistics are of the finished ones$' $D/out \
  || fail "not interrupted after 1280 samples: $(grep -A1 interrupted $D/out) $(err)"
[ "$(grep -c '^mass' $D/out)" = 2 ] || fail "the workbench did not go on after the interruption"
grep -Eq '^solved +1280$' $D/out || fail "solved is not the 1280 finished samples"
grep -Eq '^    mean +3\.05[0-9]+$' $D/out || fail "the mean roll of the finished samples is not about 3.05 deg"
[ "$(wc -l < $D/r.csv)" = 1281 ] || fail "rows file: $(wc -l < $D/r.csv) lines for 1280 samples"
expect_exit 0 $KS -v $V -e "mc 1280 threads=2 seed=3 quantities=roll rows=$D/k.csv"
cmp -s $D/r.csv $D/k.csv || fail "the kept rows are not the first 1280 samples"
finish
