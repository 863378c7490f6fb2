# sweep and Ctrl-C: a long sweep stops on SIGINT, keeps the steps finished
# in order and says where it stopped; the model is unchanged, the sweep is
# kept with those rows (export sweep writes them), and the workbench goes on
. tests/lib.sh
D=tests/out/sweep_interrupt.$$
mkdir -p $D
# about 10000 cornering solves: seconds, far longer than the wait below
printf 'show vehicle\nsweep front.N3 z 600 750 0.015 corner threads=1\nshow hardpoints\nexport sweep %s/s.csv\nshow vehicle\n' "$D" > $D/in
$KS --plain $V < $D/in > $D/out 2> $D/err &
pid=$!
# wait until the first command has printed: the sweep is next
i=0
while ! grep -q '^mass' $D/out 2>/dev/null && [ $i -lt 400 ]; do sleep 0.05; i=$((i + 1)); done
# Ctrl-C until the sweep says it was interrupted (a signal between two lines is not the sweep's)
i=0
while kill -0 $pid 2>/dev/null && ! grep -q '^interrupted' $D/out && [ $i -lt 600 ]; do
  kill -INT $pid 2>/dev/null; sleep 0.05; i=$((i + 1))
done
wait $pid
rc=$?
unwrap $D/out > $D/u && mv $D/u $D/out # (the record's texts on one line)
[ $rc = 0 ] || fail "exit status $rc, want 0 (no line failed)"
grep -Eq '^interrupted +at front\.N3 z = [0-9.]+ mm, after [0-9]+ of 10001 steps \(Ctrl-C\): the rows are the finished ones$' $D/out \
  || fail "no interruption in the record: $(head -c 400 $D/out) $(head -c 300 $D/err)"
k=$(sed -n 's/^interrupted .*, after \([0-9]*\) of 10001 steps.*/\1/p' $D/out)
grep -Eq '^    N3 +1401\.5000 +420\.0000 +672\.0000 +mm' $D/out || fail "N3 moved: $(grep N3 $D/out | head -2)"
[ "$(grep -c '^mass' $D/out)" = 2 ] || fail "the workbench did not go on after the interruption"
[ -n "$k" ] && [ "$(wc -l < $D/s.csv)" = $((k + 1)) ] || fail "export sweep: $(wc -l < $D/s.csv 2>&1) lines for the $k steps kept"
sed -n 2p $D/s.csv | grep -q '^600,' || fail "export sweep: the first row is not z = 600: $(sed -n 2p $D/s.csv)"
rm -rf $D
finish
