#!/bin/sh
# tests/pty/defects.sh - the dashboard's defects, through tmux:
#   - a long line pasted into the command line costs its length, not its
#     square (3,000 characters once took a minute, and each key of a paste
#     measured the whole line: 20,000 took 4.4 s, 1 MB hours);
#   - a fatal signal that nothing handled (SIGPIPE from a Lua io.popen,
#     SIGXCPU, SIGUSR1, and every other signal whose default ends the
#     process, the real-time ones too) gives the terminal back first, on the
#     dashboard and at the plain prompt (--plain);
#   - below 24 rows the panels stop at their last row, above the output
#     panel.
# Each failure message starts with its check's name: pasted line, fatal
# signal, short terminal.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh

# ---- a pasted line costs its length, not its square -----------------------
# The command line's drawing counts the characters it measures
# (KINESTAT_TIMING's cmdline_chars_measured): each key of a paste looks at
# what fits on the 120-column pane, whatever the line's length, so a line
# four times as long costs four times as much (it cost its square: 16).
# Counted work, not time: the same on any machine.
# paste N: a Lua line of N x's pasted and run; its count in $tmp/paste$N.n
paste() {
  start "paste$1" KINESTAT_TIMING="$tmp/paste$1.timing"
  wait_for 'kinestat> *$' "pasted line: the prompt"
  long=$(awk -v n="$1" 'BEGIN { for (i = 0; i < n; i++) printf "x" }')
  keys -l "n = #\"$long\" -- end of paste"
  wait_cmdline 'xxxxx" -- end of paste *$'
  keys Enter
  wait_for 'Lua: done' "pasted line: the pasted line, run"
  keys 'print(n .. "=len")' Enter
  wait_for "^$1=len *\$" "pasted line: the pasted line's length"
  keys 'quit' Enter
  ended "paste$1" 0
  sed -n 's/^cmdline_chars_measured //p' "$tmp/paste$1.timing" > "$tmp/paste$1.n"
}
paste 2000
paste 8000
short=$(cat "$tmp/paste2000.n") long=$(cat "$tmp/paste8000.n")
if [ -z "$short" ] || [ -z "$long" ] || [ "$short" -lt 2000 ]; then
  fail "pasted line: no count of the command line's work: '$short' '$long'"
elif [ $((long * 10)) -gt $((short * 45)) ]; then
  fail "pasted line: 4 x the line, $((long * 10 / short))/10 x the work ($short, $long characters measured)"
fi

# ---- fatal signals restore the terminal ------------------------------------
for sig in PIPE XCPU USR1; do
  start "sig$sig"
  wait_for 'kinestat> *$' "fatal signal: the prompt"
  wait_file "$tmp/sig$sig.pid"
  if [ $sig = PIPE ]; then   # from the workbench's own Lua: a pipe nobody reads
    # (4 MB to a reader that reads nothing and ends: once the pipe is full
    # the write waits for it to end, then SIGPIPE, whenever that is)
    keys 'local p = io.popen("true", "w"); for i = 1, 64 do p:write(("x"):rep(65536)) end; p:flush()' Enter
  else
    kill -"$sig" "$(cat "$tmp/sig$sig.pid")"
  fi
  case $sig in PIPE) want=141;; XCPU) want=152;; USR1) want=138;; esac
  ended "sig$sig" "$want"
done
# every other signal whose default ends the process (Linux numbers: HUP QUIT
# ILL TRAP ABRT BUS FPE USR2 ALRM STKFLT XFSZ VTALRM PROF IO PWR SYS, and the
# real-time signals, SIGRTMIN 34 to SIGRTMAX 64 with glibc), sent to the
# workbench: each gives the terminal back and ends the process by itself
# killed NAME N: the workbench (started with $args) sent signal N at its prompt
killed() {
  start "$1"
  wait_for 'kinestat> *$' "fatal signal: the prompt ($1)"
  wait_file "$tmp/$1.pid"
  kill -"$2" "$(cat "$tmp/$1.pid")"
  ended "$1" $(($2 + 128))
}
for n in 1 3 4 5 6 7 8 12 14 16 25 26 27 29 30 31 34 35 50 64; do killed "sig$n" "$n"; done
# and the plain prompt (--plain: readline, whose own signal handling is off)
args="--plain"
for n in 1 10 15 34; do killed "plain$n" "$n"; done
start plainPIPE
wait_for 'kinestat> *$' "fatal signal: the plain prompt (SIGPIPE)"
keys 'local p = io.popen("true", "w"); for i = 1, 64 do p:write(("x"):rep(65536)) end; p:flush()' Enter
ended plainPIPE 141
args=""

# ---- short terminals --------------------------------------------------------
start short
wait_for 'kinestat> *$' "short terminal: the prompt"
keys 'print("line of output")' Enter
wait_for '^line of output' "short terminal: the output"
for rows in 20 14 12 10 8; do
  T resize-window -t ks -x 120 -y $rows
  wait_for "\\| 120x$rows \\|" "short terminal: the status bar at $rows rows"
  # the panels' rows end where the output panel's rule starts: no corner
  # row below it
  screen > "$tmp/short"
  awk '/^-- output/ { below = 1; next } below && /(FL|FR|RL|RR) +30\.000|corner +ks N\/mm|hardpoints:|point \(mm\)/ { print; bad = 1 } END { exit bad }' "$tmp/short" \
    || { fail "short terminal: at $rows rows a panel draws over the output:"; sed 's/^/     | /' "$tmp/short"; }
  grep -q '^-- output' "$tmp/short" || { fail "short terminal: no output panel at $rows rows"; sed 's/^/     | /' "$tmp/short"; }
done
keys 'quit' Enter
ended short 0

[ "$fails" = 0 ] && echo "pty defects: all checks passed"
[ "$fails" = 0 ]
