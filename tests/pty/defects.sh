#!/bin/sh
# tests/pty/defects.sh - issue 15, the dashboard's defects, through tmux:
#   defect 20: a long line pasted into the command line is taken in linear
#              time (3,000 characters used to take a minute);
#   defect 21: a fatal signal that nothing handled (SIGPIPE from a Lua
#              io.popen, SIGXCPU, SIGUSR1, and every other signal whose
#              default ends the process, the real-time ones too) gives the
#              terminal back first, on the dashboard and at the plain
#              prompt (--plain);
#   defect 22: below 24 rows the panels stop at their last row, above the
#              output panel.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh

# ---- defect 20: a pasted line of 3,000 characters --------------------------
start paste
wait_for 'kinestat> *$' "defect 20: the prompt"
long=$(awk 'BEGIN { for (i = 0; i < 3000; i++) printf "x" }')
keys -l "n = #\"$long\" -- end of paste"
wait_cmdline 'xxxxx" -- end of paste *$'
keys Enter
wait_for 'Lua: done' "defect 20: the pasted line, run"
keys 'print(n .. "=len")' Enter
wait_for '^3000=len *$' "defect 20: the pasted line's length"
keys 'quit' Enter
ended paste 0

# ---- defect 21: fatal signals restore the terminal -------------------------
for sig in PIPE XCPU USR1; do
  start "sig$sig"
  wait_for 'kinestat> *$' "defect 21: the prompt"
  wait_file "$tmp/sig$sig.pid"
  if [ $sig = PIPE ]; then   # from the workbench's own Lua: a pipe nobody reads
    keys 'local p = io.popen("true", "w"); os.execute("sleep 0.5"); for i = 1, 64 do p:write(("x"):rep(65536)) end; p:flush()' Enter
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
  wait_for 'kinestat> *$' "defect 21: the prompt ($1)"
  wait_file "$tmp/$1.pid"
  kill -"$2" "$(cat "$tmp/$1.pid")"
  ended "$1" $(($2 + 128))
}
for n in 1 3 4 5 6 7 8 12 14 16 25 26 27 29 30 31 34 35 50 64; do killed "sig$n" "$n"; done
# and the plain prompt (--plain: readline, whose own signal handling is off)
args="--plain"
for n in 1 10 15 34; do killed "plain$n" "$n"; done
start plainPIPE
wait_for 'kinestat> *$' "defect 21: the plain prompt (SIGPIPE)"
keys 'local p = io.popen("true", "w"); os.execute("sleep 0.5"); for i = 1, 64 do p:write(("x"):rep(65536)) end; p:flush()' Enter
ended plainPIPE 141
args=""

# ---- defect 22: short terminals ---------------------------------------------
start short
wait_for 'kinestat> *$' "defect 22: the prompt"
keys 'print("line of output")' Enter
wait_for '^line of output' "defect 22: the output"
for rows in 20 14 12 10 8; do
  T resize-window -t ks -x 120 -y $rows
  wait_for "\\| 120x$rows \\|" "defect 22: the status bar at $rows rows"
  # the panels' rows end where the output panel's rule starts: no corner
  # row below it
  screen > "$tmp/short"
  awk '/^-- output/ { below = 1; next } below && /(FL|FR|RL|RR) +30\.000|corner +ks N\/mm|hardpoints:|point \(mm\)/ { print; bad = 1 } END { exit bad }' "$tmp/short" \
    || { fail "defect 22: at $rows rows a panel draws over the output:"; sed 's/^/     | /' "$tmp/short"; }
  grep -q '^-- output' "$tmp/short" || { fail "defect 22: no output panel at $rows rows"; sed 's/^/     | /' "$tmp/short"; }
done
keys 'quit' Enter
ended short 0

[ "$fails" = 0 ] && echo "pty defects: all checks passed"
[ "$fails" = 0 ]
