#!/bin/sh
# tests/cli/fifo_read.sh - a file kinestat reads that is not a regular file
# (a FIFO no one writes, a directory, a device) is refused at once, naming
# the file, by every command that reads one: -v, -s, load, run, mc summary,
# import chrono, doe FILE.lua; the live model stays as it was.  /dev/stdin
# (a pipe the shell gave) is still read.  A kinestat that waits on the FIFO
# (the bug) is killed by the test after a bounded poll and fails it: the
# test never hangs.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch fifo_read
mkfifo "$T/fifo" "$T/fifo.lua"
# ends NAME ARGS...: kinestat ARGS in the background, its stdin from
# $T/NAME.in when there is one; polls (at most ~30 s) until it ends; one
# that does not is killed and fails the test.  Its status in $T/NAME.rc,
# its output in $T/NAME.out and $T/NAME.err.
ends() {
  n=$1; shift
  [ -f "$T/$n.in" ] || : > "$T/$n.in"
  rm -f "$T/$n.rc" "$T/$n.pid"
  ( sh -c 'echo $$ > "$0.pid"; exec "$@"' "$T/$n" "$KSABS" "$@" < "$T/$n.in" > "$T/$n.out" 2> "$T/$n.err"
    echo $? > "$T/$n.rc" ) &
  i=0
  while [ ! -s "$T/$n.rc" ] && [ $i -lt 300 ]; do sleep 0.1; i=$((i + 1)); done
  if [ ! -s "$T/$n.rc" ]; then
    kill "$(cat "$T/$n.pid")" 2> /dev/null
    wait
    fail "$n: kinestat still waits on the FIFO (killed): $*"
    return 1
  fi
  wait
}
# refused NAME MESSAGE ARGS...: ends with status 1 and the message on stderr
refused() {
  n=$1 msg=$2; shift 2
  ends "$n" "$@" || return
  [ "$(cat "$T/$n.rc")" = 1 ] || fail "$n: exit $(cat "$T/$n.rc"), want 1: $(cat "$T/$n.err")"
  grep -Fq -- "$msg" "$T/$n.err" || fail "$n: stderr is not '$msg': $(cat "$T/$n.err")"
}
F="it is a FIFO (named pipe), not a regular file"
refused v "kinestat: $T/fifo: cannot open the vehicle file: $F" -v "$T/fifo" -e 'show vehicle'
refused s "kinestat: cannot open $T/fifo: $F" -s "$T/fifo"
refused load "kinestat: $T/fifo: cannot open the vehicle file: $F" -v "$VABS" -e "load $T/fifo"
refused run "kinestat: run $T/fifo: cannot open $T/fifo: $F" -v "$VABS" -e "run $T/fifo"
refused summary "kinestat: mc summary: $T/fifo: cannot open: $F" -v "$VABS" -e "mc summary $T/fifo"
refused import "kinestat: $T/fifo: cannot open the Chrono file: $F" -v "$VABS" -e "import chrono $T/fifo tyre_radius=300"
refused design "kinestat: doe: $T/fifo.lua: cannot open the design file: $F" -v "$VABS" -e "doe $T/fifo.lua"
# the workbench goes on, the model as it was: the paper's vehicle, K FL 22.187
printf 'load %s\nimport chrono %s tyre_radius=300\nrun %s\ncorner 3\nshow vehicle\n' "$T/fifo" "$T/fifo" "$T/fifo" \
  > "$T/plain.in"
ends plain --plain -v "$VABS"
grep -q '^vehicle  *Zhou, Kim & Choi 2020' "$T/plain.out" && grep -Fq "$VABS" "$T/plain.out" ||
  fail "the model changed after the refusals: $(cat "$T/plain.out")"
grep -Eq '^roll  *3\.0526 +deg' "$T/plain.out" || fail "the paper's roll at AY 3 (3.0526 deg) is missing: $(cat "$T/plain.out")"
[ "$(grep -c "$F" "$T/plain.err")" -ge 3 ] || fail "the workbench's refusals: $(cat "$T/plain.err")"
# a directory and a character device, by name
mkdir "$T/dir"
refused dir "kinestat: $T/dir: cannot open the vehicle file: it is a directory, not a regular file" -v "$T/dir" -e 'show vehicle'
refused null "kinestat: /dev/null: cannot open the Chrono file: it is a character device, not a regular file" \
  -v "$VABS" -e 'import chrono /dev/null tyre_radius=300'
# /dev/stdin, a pipe: read as before (a vehicle file and a study)
cat "$V" | "$KS" -v /dev/stdin -e 'corner 3' > "$T/piped" 2>&1 || fail "-v /dev/stdin through a pipe: $(cat "$T/piped")"
grep -Eq '^roll  *3\.0526 +deg' "$T/piped" || fail "-v /dev/stdin: the paper's roll at AY 3 (3.0526 deg): $(cat "$T/piped")"
echo 'print(string.format("%.4f", kinestat.corner(3).roll_deg))' | "$KS" -v "$V" -s /dev/stdin > "$T/study" 2>&1
[ "$(cat "$T/study")" = 3.0526 ] || fail "-s /dev/stdin through a pipe: $(cat "$T/study")"
finish
