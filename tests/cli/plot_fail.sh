# plot failures: no gnuplot on PATH, a gnuplot that fails or stops reading,
# bad arguments; the message is clear and the workbench goes on
. tests/lib.sh
D=build/tests/out/plot_fail.$$
mkdir -p $D

# no gnuplot on PATH: plot roll says so, the next command still works, and
# the chart's data can still be exported
printf 'corner 3\nplot roll\nshow vehicle\nexport roll %s/roll.csv\n' "$D" > $D/in
PATH=/nonexistent "$KSABS" --plain $V < $D/in > $D/out 2> $D/err
rc=$?
[ $rc = 1 ] || fail "exit status $rc after a failed plot in line mode, want 1"
grep -q 'kinestat: plot: gnuplot is not on PATH: install gnuplot' $D/err || fail "no clear message: $(cat $D/err)"
grep -Eq '^mass +1000\.0000 +kg' $D/out || fail "show vehicle did not run after the failed plot"
grep -Eq '^roll +3\.0526 +deg' $D/out || fail "corner did not print"
[ "$(tail -n 1 $D/roll.csv | cut -d, -f2 | cut -c1-6)" = "3.0525" ] || fail "export after the failed plot: $(tail -n 1 $D/roll.csv)"
# batch mode: the message, exit 1
PATH=/nonexistent "$KSABS" -v $V -e 'corner 3' -e 'plot roll' > $D/out 2> $D/err
[ $? = 1 ] || fail "batch: exit status after a failed plot"
grep -q 'gnuplot is not on PATH' $D/err || fail "batch: no message"

# a gnuplot that fails: its message is quoted
mkdir -p $D/bin
printf '#!/bin/sh\ncat > /dev/null\necho "         line 7: no such terminal" >&2\nexit 1\n' > $D/bin/gnuplot
chmod +x $D/bin/gnuplot
printf 'corner 3\nplot roll to %s/r.png\nshow vehicle\n' "$D" > $D/in
PATH=$PWD/$D/bin:$PATH "$KSABS" --plain $V < $D/in > $D/out 2> $D/err
grep -q 'plot: gnuplot (.*) failed (exit 1): line 7: no such terminal' $D/err || fail "failing gnuplot: $(cat $D/err)"
grep -Eq '^mass +1000\.0000 +kg' $D/out || fail "show vehicle did not run after gnuplot failed"

# a gnuplot that quits without reading: a broken pipe never kills the
# process (a big chart: more than a pipe holds)
printf '#!/bin/sh\nexec 0<&-\nexit 0\n' > $D/bin/gnuplot
printf 'sweep ay 0 7 0.01\nplot sweep to %s/s.png\nshow vehicle\n' "$D" > $D/in
PATH=$PWD/$D/bin:$PATH "$KSABS" --plain $V < $D/in > $D/out 2> $D/err
rc=$?
[ $rc = 1 ] || fail "broken pipe: exit status $rc (141 would be SIGPIPE)"
grep -Eq 'plot: gnuplot \(.*\) (stopped reading the chart: broken pipe|did not finish the chart)' $D/err \
  || fail "broken pipe: message $(cat $D/err)"
grep -Eq '^mass +1000\.0000 +kg' $D/out || fail "show vehicle did not run after the broken pipe"

# bad arguments: usage messages that name the accepted values
bad() { # bad REGEX COMMAND...
  pat=$1; shift
  expect_exit 1 $KS -v $V "$@"
  expect_err_match "$pat"
}
bad 'plot: which chart\? \(accepted: roll, springs, cg, gradient, geometry, sweep, loads, travel, steer, mc, pitch, gg, forces, screw, opt\); usage: plot CHART \[ARGS\] \[to window\|terminal\|FILE\] \[size WxH\]' -e 'plot'
bad "plot: unknown chart 'rol'; did you mean 'roll'\? \(accepted: roll, springs, cg, gradient, geometry, sweep, loads, travel, steer, mc, pitch, gg, forces, screw, opt\)" -e 'plot rol'
bad 'plot roll: no cornering result yet \(run corner AY first\)' -e 'plot roll to x.png'
bad 'plot springs: no cornering result yet' -e 'plot springs'
bad 'plot sweep: no sweep yet' -e 'plot sweep'
bad "cannot tell the format of 'r.jpg' \(accepted: FILE.png, FILE.svg, FILE.pdf, window, terminal\)" -e 'corner 3' -e 'plot roll to r.jpg'
bad "plot roll: 'to' wants window\|terminal\|FILE after it" -e 'corner 3' -e 'plot roll to'
bad 'size must be WIDTHxHEIGHT \(e.g. 800x600\)' -e 'corner 3' -e 'plot roll size big'
bad 'size must be WIDTHxHEIGHT, 10x5 to 10000x10000' -e 'corner 3' -e 'plot roll size 5x5'
bad "plot roll: one word too many \('3'\)" -e 'corner 3' -e 'plot roll 3'
bad 'usage: plot gradient AY0 AY1 \[STEP\] \[model=paper\|linkage\]' -e 'plot gradient 0'
bad 'plot gradient: AY1 \(m/s\^2\) must be a finite number' -e 'plot gradient 0 x'
bad 'plot: STEP must not be zero' -e 'plot gradient 0 7 0'
bad "plot gradient: unknown model 'adams' \(accepted: paper, linkage\)" -e 'plot gradient 0 7 model=adams'
bad "plot geometry: unknown axle or corner 'middle' \(accepted: front, rear, FL, FR, RL, RR\)" -e 'plot geometry middle'
bad 'export roll: FILE.csv is missing; usage: export roll FILE.csv' -e 'export roll'
bad "export: unknown chart 'hist'" -e 'export hist x.csv'
bad "export: cannot write '/nonexistent/x.csv'" -e 'corner 3' -e 'export roll /nonexistent/x.csv'
# export's own usage (not plot's destinations), for every chart
bad "export roll: one word too many \('b'\); usage: export roll FILE\.csv" -e 'corner 3' -e 'export roll a b'
bad "export geometry: one word too many \('c'\); usage: export geometry \[AXLE_OR_CORNER\] FILE\.csv" -e 'export geometry a b c'
bad 'export gradient: FILE.csv is missing; usage: export gradient AY0 AY1 \[STEP\] FILE\.csv \[model=paper\|linkage\]' -e 'export gradient 0 g.csv'
bad "export sweep: one word too many \('b'\); usage: export sweep \[loads\] FILE\.csv" \
  -e 'sweep ay 0 1 1' -e 'export sweep loads a b'
expect_exit 1 $KS -v $V -e 'corner 3' -e 'export roll a b'
grep -q 'FILE.png\|size WxH' /tmp/ks_err.$$ && fail "export's usage offers plot's destinations: $(err)"
bad "plot roll: one word too many \('3'\); usage: plot roll \[to window\|terminal\|FILE\] \[size WxH\]" -e 'corner 3' -e 'plot roll 3'
# too many steps: a count that reads, not 300 digits
bad 'export: more than 10\^15 steps from 0 to 1 by 1e-300; at most 10001' -e 'export gradient 0 1 1e-300 f.csv'
[ "$(err | wc -c)" -lt 200 ] || fail "the step-count message is $(err | wc -c) bytes long"
bad 'plot: 100001 steps from 0 to 1 by 1e-05; at most 10001' -e 'plot gradient 0 1 1e-5'
# a file that cannot be written is named (with or without gnuplot on PATH)
bad "plot: cannot write '/nonexistent/x.png': No such file or directory" -e 'corner 3' -e 'plot roll to /nonexistent/x.png'
PATH=/nonexistent "$KSABS" -v $V -e 'corner 3' -e 'plot roll to /nonexistent/x.svg' > $D/out 2> $D/err
grep -q "plot: cannot write '/nonexistent/x.svg': No such file or directory" $D/err || fail "no gnuplot: $(cat $D/err)"
bad "plot: cannot write 'README.md/x.png': Not a directory" -e 'corner 3' -e 'plot roll to README.md/x.png'
mkdir -p $D/dir.png
bad "plot: cannot write '$D/dir.png': it is a directory" -e 'corner 3' -e "plot roll to $D/dir.png"
# a failing gnuplot drawing to a file names the file
printf '#!/bin/sh\ncat > /dev/null\necho "cannot open file; output not changed" >&2\nexit 1\n' > $D/bin/gnuplot
PATH=$PWD/$D/bin:$PATH "$KSABS" -v $V -e 'corner 3' -e "plot roll to $D/r.png" > $D/out 2> $D/err
grep -q "failed (exit 1): cannot open file; output not changed (drawing to '$D/r.png')" $D/err || fail "failing gnuplot, file not named: $(cat $D/err)"
# a failed plot or export writes no file
[ ! -e r.jpg ] && [ ! -e x.png ] || fail "a refused plot wrote a file"
rm -rf $D
finish
