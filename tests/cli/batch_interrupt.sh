# Ctrl-C in batch (-e): mc, doe and sweep stop, keep the rows they finished
# in order (mc and doe in their rows= file, with the statistics of what was
# finished; sweep in its record, saying where it stopped), the -e lines after
# them do not run, and the exit status is 130.  The progress shows on stderr
# when stderr is a terminal (a tmux pane here), never when it is a file.
# Each run is started in the pane; the test waits (a bounded poll) until the
# run's progress line shows, which proves the command is running, then sends
# it SIGINT once with kill -INT: nothing depends on timing.
. tests/lib.sh
need tmux
scratch batch_interrupt
SOCK="ks_batch_$$"
TM() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'TM kill-server 2>/dev/null; rm -rf "$T"' EXIT
wait_for() { # wait_for FILE-OR-PANE REGEX WHAT: poll (at most ~30 s)
  i=0
  while [ $i -lt 300 ]; do
    if [ "$1" = pane ]; then TM capture-pane -p -J -t ks > "$T/screen" 2>/dev/null; f="$T/screen"; else f=$1; fi
    grep -Eq -- "$2" "$f" 2>/dev/null && return 0
    sleep 0.1; i=$((i + 1))
  done
  fail "$3 never showed /$2/: $(head -c 600 "$f" 2>/dev/null)"; return 1
}
# batch NAME LINE PROGRESS: kinestat -v V -e LINE -e 'show vehicle' in the
# pane, stdout to $T/NAME.out, stderr on the terminal; once PROGRESS shows,
# one SIGINT; then its exit status in $T/NAME.rc and the pane in $T/NAME.pane
batch() {
  cat > "$T/$1.sh" <<EOF
sh -c 'echo \$\$ > "$T/$1.pid"; exec "$KSABS" -v "$VABS" -e "\$0" -e "show vehicle"' '$2' > "$T/$1.out"
echo \$? > "$T/$1.rc"
EOF
  # (a run that ends before its progress was seen - a fast machine - is
  # run again, up to five times: the signal must land while it runs)
  for attempt in 1 2 3 4 5; do
    rm -f "$T/$1.rc" "$T/$1.pid"
    TM new-session -d -s ks -x 200 -y 50 "env HOME=$T TERM=screen sh $T/$1.sh; sleep 300"
    i=0 seen=""
    while [ $i -lt 300 ] && [ ! -s "$T/$1.rc" ]; do
      TM capture-pane -p -J -t ks > "$T/screen" 2>/dev/null
      if grep -Eq -- "$3" "$T/screen"; then seen=1; break; fi
      sleep 0.05; i=$((i + 1))
    done
    [ -n "$seen" ] && break
    TM kill-server 2>/dev/null
  done
  [ -n "$seen" ] || fail "$1: the progress on the terminal never showed /$3/ in five runs"
  [ -n "$seen" ] && kill -INT "$(cat "$T/$1.pid")"
  wait_for "$T/$1.rc" '^[0-9]+$' "$1: the end of the run"
  TM capture-pane -p -J -t ks > "$T/$1.pane"
  TM kill-server 2>/dev/null
  unwrap "$T/$1.out" > "$T/$1.u" && mv "$T/$1.u" "$T/$1.out" # (the record's texts on one line)
  [ "$(cat "$T/$1.rc")" = 130 ] || fail "$1: exit status $(cat "$T/$1.rc"), want 130"
  grep -q '^mass' "$T/$1.out" && fail "$1: the -e line after the interrupted one ran"
  grep -Fq "kinestat: interrupted (Ctrl-C) in -e '$2'; the lines after it were not run" "$T/$1.pane" ||
    fail "$1: no interruption message on stderr: $(cat "$T/$1.pane")"
}

# mc: the statistics of the K finished samples, and exactly the first K rows
batch mc "mc 1000000 threads=1 seed=3 quantities=roll rows=$T/mc.csv" '[0-9]+ of 1000000 samples +[0-9]+%'
grep -Eq '^interrupted +after [0-9]+ of 1000000 samples \(Ctrl-C\): the statistics are of the finished ones$' \
  "$T/mc.out" || fail "mc: no interruption in the record: $(head -c 400 "$T/mc.out")"
k=$(sed -n 's/^interrupted *after \([0-9]*\) of.*/\1/p' "$T/mc.out")
if [ -n "$k" ] && [ "$k" -gt 0 ] && [ "$k" -lt 1000000 ]; then
  grep -Eq "^solved +$k\$" "$T/mc.out" || fail "mc: solved is not the $k finished samples"
  grep -Eq '^    mean +3\.05[0-9]+$' "$T/mc.out" || fail "mc: the mean roll of the finished samples is not about 3.05 deg"
  [ "$(wc -l < "$T/mc.csv")" = $((k + 1)) ] || fail "mc: rows file: $(wc -l < "$T/mc.csv") lines for $k samples"
  expect_exit 0 "$KS" -v "$V" -e "mc $k threads=2 seed=3 quantities=roll rows=$T/mc_k.csv"
  cmp -s "$T/mc.csv" "$T/mc_k.csv" || fail "mc: the kept rows are not the first $k samples"
else
  fail "mc: samples kept: '$k'"
fi

# doe: the first K variants of the full factorial (10001 x 100, the last
# factor fastest) in the rows file: those of the design cut after the first
# factor's value in the last row
batch doe "doe front.N3.z 600 700 0.01 rear.N3.x -1500 -1401 1 quantities=roll threads=1 rows=$T/doe.csv" \
  '[0-9]+ of 1000100 variants +[0-9]+%'
k=$(sed -n 's/^interrupted *after \([0-9]*\) of 1000100 variants (Ctrl-C): the rows are the finished ones$/\1/p' "$T/doe.out")
if [ -n "$k" ] && [ "$k" -gt 0 ]; then
  [ "$(wc -l < "$T/doe.csv")" = $((k + 1)) ] || fail "doe: rows file: $(wc -l < "$T/doe.csv") lines for $k variants"
  z=$(tail -n 1 "$T/doe.csv" | awk -F, '{ print $3 }')
  expect_exit 0 "$KS" -v "$V" -e "doe front.N3.z 600 $z 0.01 rear.N3.x -1500 -1401 1 quantities=roll rows=$T/doe_k.csv"
  head -n $((k + 1)) "$T/doe_k.csv" | cmp -s "$T/doe.csv" - || fail "doe: the kept rows are not the first $k variants"
else
  fail "doe: no interruption in the record: $(head -c 400 "$T/doe.out")"
fi

# sweep: the record keeps the K steps finished and says where it stopped
batch sweep "sweep front.N3 z 600 750 0.015 corner threads=1" 'what-if at 6[0-9.]+ mm +[0-9]+%'
grep -Eq '^interrupted +at front\.N3 z = [0-9.]+ mm, after [0-9]+ of 10001 steps \(Ctrl-C\): the rows are the finished ones$' \
  "$T/sweep.out" || fail "sweep: no interruption in the record: $(tail -c 400 "$T/sweep.out")"
k=$(sed -n 's/^interrupted .*, after \([0-9]*\) of 10001 steps.*/\1/p' "$T/sweep.out")
at=$(sed -n 's/^interrupted *at front\.N3 z = \([0-9.]*\) mm,.*/\1/p' "$T/sweep.out")
if [ -n "$k" ] && [ "$k" -gt 1 ]; then
  # the data's last row is step K (z = 600 + 0.015 (K - 1)); the sweep to it gives the same rows
  last=$(awk '$1 ~ /^[67][0-9][0-9]\.[0-9]+$/ && NF == 7 { z = $1 } END { print z }' "$T/sweep.out")
  [ "$(awk '$1 ~ /^[67][0-9][0-9]\.[0-9]+$/ && NF == 7' "$T/sweep.out" | wc -l)" = "$k" ] ||
    fail "sweep: the record does not hold $k rows"
  awk -v z="$last" -v a="$at" -v k="$k" 'BEGIN { if ((z - 600) / 0.015 + 1 - k > 1e-6 || (z - 600) / 0.015 + 1 - k < -1e-6 ||
    (a - z - 0.015) > 1e-4 || (a - z - 0.015) < -1e-4) exit 1 }' || fail "sweep: last row $last, stopped at $at, $k steps"
  expect_exit 0 "$KS" -v "$V" -e "sweep front.N3 z 600 $last 0.015 corner threads=2"
  awk 'NF == 7 && $1 ~ /^[67]/' "$T/sweep.out" > "$T/sweep.rows"
  out | awk 'NF == 7 && $1 ~ /^[67]/' > "$T/sweep_k.rows"
  cmp -s "$T/sweep.rows" "$T/sweep_k.rows" || fail "sweep: the kept rows are not the first $k steps"
else
  fail "sweep: steps kept: '$k'"
fi

# stderr not a terminal: no progress written, over a run far longer than
# the 0.3 s after which a terminal's would show (a million samples,
# interrupted after 2 s: timeout's 124 says it was still running)
expect_exit 124 timeout -s INT 2 "$KS" -v "$V" -e 'mc 1000000 threads=1 seed=3 quantities=roll'
grep -q "%" /tmp/ks_err.$$ && fail "progress on a stderr that is no terminal: $(head -c 200 /tmp/ks_err.$$)"
finish
