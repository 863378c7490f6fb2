# sweep and Ctrl-C: a long sweep stops on SIGINT with KS_EINTR's message,
# the model is unchanged, no sweep is kept, and the workbench goes on (issue 6)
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
while kill -0 $pid 2>/dev/null && ! grep -q 'interrupted at' $D/err && [ $i -lt 600 ]; do
  kill -INT $pid 2>/dev/null; sleep 0.05; i=$((i + 1))
done
wait $pid
rc=$?
[ $rc = 1 ] || fail "exit status $rc, want 1 (a failed line)"
grep -Eq 'kinestat: sweep: interrupted at front.N3 z = [0-9.]+ mm \([0-9]+ of 10001 steps done\); the model is unchanged' $D/err \
  || fail "no interruption message: $(head -c 400 $D/err)"
grep -Eq '^    N3 +1401\.5000 +420\.0000 +672\.0000 +mm' $D/out || fail "N3 moved: $(grep N3 $D/out | head -2)"
grep -q 'export sweep: no sweep yet' $D/err || fail "an interrupted sweep was kept"
[ "$(grep -c '^mass' $D/out)" = 2 ] || fail "the workbench did not go on after the interruption"
[ ! -e $D/s.csv ] || fail "export wrote a file"
rm -rf $D
finish
