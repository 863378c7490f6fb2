# mc and Ctrl-C (issue 13): a long mc stops on SIGINT, says so, and keeps the
# samples finished in order: its rows file holds exactly the first K rows of
# the same mc run to K samples, and the workbench goes on.
. tests/lib.sh
scratch mc_interrupt
D=$T
# 100000 samples on one thread: many seconds, far longer than the wait below
printf 'show vehicle\nmc 100000 threads=1 seed=3 quantities=roll rows=%s/r.csv\nshow vehicle\n' "$D" > $D/in
$KS --plain $V < $D/in > $D/out 2> $D/err &
pid=$!
i=0
while ! grep -q '^mass' $D/out 2>/dev/null && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
sleep 0.3
i=0
while kill -0 $pid 2>/dev/null && ! grep -q '^interrupted' $D/out && [ $i -lt 600 ]; do
  kill -INT $pid 2>/dev/null; sleep 0.1; i=$((i + 1))
done
wait $pid
unwrap $D/out > $D/u && mv $D/u $D/out # (the record's texts on one line)
grep -Eq '^interrupted +after [0-9]+ of 100000 samples \(Ctrl-C\): the statistics are of the finished ones$' $D/out \
  || fail "no interruption in the record: $(head -c 400 $D/out) $(head -c 300 $D/err)"
k=$(sed -n 's/^interrupted *after \([0-9]*\) of.*/\1/p' $D/out)
[ -n "$k" ] && [ "$k" -gt 0 ] && [ "$k" -lt 100000 ] || fail "samples kept: '$k'"
[ "$(grep -c '^mass' $D/out)" = 2 ] || fail "the workbench did not go on after the interruption"
grep -Eq "^solved +$k\$" $D/out || fail "solved is not the $k finished samples"
[ "$(wc -l < $D/r.csv)" = $((k + 1)) ] || fail "rows file: $(wc -l < $D/r.csv) lines for $k samples"
expect_exit 0 $KS -v $V -e "mc $k threads=2 seed=3 quantities=roll rows=$D/k.csv"
cmp -s $D/r.csv $D/k.csv || fail "the kept rows are not the first $k samples"
finish
