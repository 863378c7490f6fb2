#!/bin/sh
# tests/pty/workbench.sh - the dashboard through a real pseudo-terminal
# (tmux send-keys / capture-pane, the way tig tests its screens).
# Every wait polls the screen in a bounded loop: nothing depends on timing.
# A private tmux server (-L), a temporary HOME and history file: the user's
# tmux, ~/.kinestat_history and ~/.inputrc are never touched.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
# a vehicle file that tries to run a program
{ echo "os.execute('touch $tmp/marker')"; cat vehicles/zhou2020.lua; } > "$tmp/evil.lua"

# ---- session 1: the dashboard -----------------------------------------------
start one
wait_for 'kinestat> *$' "the prompt"
wait_for 'hardpoints front: FL \(FR mirrored\)' "the hardpoints panel"
wait_for ' N51 +upper_arm_rear +1294\.000 +420\.000 +666\.000' "a hardpoint with its alias"
wait_for 'FL +30\.0 +0\.8600 +22\.187' "FL K = 22.187 (the paper's Table 4)"
wait_for 'RL +30\.0 +0\.8408 +21\.210' "RL K = 21.210 (the paper's Table 4)"
wait_for 'S_H v +423\.8 +-167\.3 +2222\.2 mm/rad' "FL's S_H, v (the paper's Table 4)"
wait_for '^.* w +0\.729 +-0\.617 +0\.296' "FL's S_H, w"
wait_for 'r_s s +0\.117 +-0\.439 +0\.891' "FL's r_s, s (the paper's Table 4)"
wait_for 'r x s +669\.0 +-1169\.8 +-664\.2 mm' "FL's r_s, r x s"
wait_for 'AY>0 left turn; roll>0 left side up;' "the sign conventions"

# corner 3.0: the paper's roll at AY 3 (3.053 deg) appears on the dashboard
keys 'corner 3.0' Enter
wait_for 'roll +3\.05[0-9]* deg' "the cornering panel with roll 3.05"
wait_for 'converged after' "the converged flag"

# a hardpoint change moves K at once
keys 'set front.N3 1401.5 420 700' Enter
wait_for 'FL +30\.0 +0\.8703 +22\.721' "FL K changed to 22.721"
wait_for 'N3 +strut_upper +1401\.500 +420\.000 +700\.000' "N3 moved in the hardpoints panel"
wait_for '^ kinestat \| Zhou, Kim & Choi 2020, Tables 1-3 \* \|' "the * of a model that differs from its file"
wait_for 'r_s s +0\.112 +-0\.419 +0\.901' "r_s turned"
wait_for 'S_H v +423\.8 +-167\.3 +2222\.2' "S_H unchanged by the strut"
grep -Eq 'FL +30\.0 +0\.8600 +22\.187' "$tmp/screen" && fail "the old K 22.187 is still shown"
wait_for 'no result yet' "the old cornering result cleared"

# tab completion: a command, a corner, a hardpoint, a file name
keys 'sel' Tab
wait_cmdline '^kinestat> select +$'
keys 'R' Tab Tab
wait_for 'completions:' "the list of completions"
wait_for '^  RL  RR' "RL and RR offered"
keys 'L' Enter
wait_for 'hardpoints corner RL' "select RL"
keys 'set front.upper_b' Tab
wait_cmdline '^kinestat> set front\.upper_ball_joint +$'
keys C-u 'show ha' Tab
wait_cmdline '^kinestat> show hardpoints +$'
keys C-u 'load vehicles/zhou2' Tab
wait_cmdline '^kinestat> load vehicles/zhou2020\.lua +$'
keys C-u
# completion offers only what applies to the form typed: plot geometry has view=, plot roll not
keys 'plot geometry ' Tab Tab
wait_for '^  .*view=3d  view=front  view=side  view=top' "plot geometry's view= offered"
keys C-u 'plot roll ' Tab Tab
wait_for '^  size  to *$' "plot roll: only to and size"
screen | grep -A2 'plot roll' | grep -q 'view=' && fail "plot roll offers view="
keys C-u 'set FL.N1 d' Tab Tab
wait_for '^  dx=  dy=  dz= *$' "set POINT offers dx= dy= dz="
keys C-u

# history: Up recalls the last line, Ctrl-R searches
keys Up
wait_cmdline '^kinestat> select RL'
keys C-u C-r 'set fr'
wait_cmdline 'reverse-i-search.*set front\.N3 1401\.5 420 700'
keys C-g C-u

# a Lua line, and an unfinished chunk on the secondary prompt
keys 'for i = 1, 2 do' Enter
wait_cmdline '^>> *$'
keys 'print("lua-line-" .. i * 21) end' Enter
wait_for 'lua-line-42' "the Lua chunk's output"
wait_cmdline '^kinestat> *$'

# run SCRIPT.lua ARGS from the dashboard: its output in the panel, its changes on screen
printf 'kinestat.spring("RR", arg[1])\nprint("study-" .. arg[2])\n' > "$tmp/study.lua"
keys "run $tmp/study.lua off ok" Enter
wait_for '^study-ok' "the study's output"
wait_for 'RR +0\.0 +0\.8408 +0\.000 +OFF' "the study's change on the dashboard"
keys 'undo' Enter
wait_for 'RR +30\.0 +0\.8408 +21\.210 +on' "undo of the study's change"

# a long output: shown from its start, PgDn and PgUp scroll the output panel
keys 'show hardpoints' Enter
wait_for '^-- output \(more below: PgDn\)' "the output panel's rule"
wait_for '^kinestat> show hardpoints' "the output from its start"
keys NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage
wait_for '^-- output \(PgUp scrolls back\)' "the output panel at its end"
wait_for '^ +spindle +-1340\.0000 +-660\.0000' "RR's last hardpoint"
keys PPage PPage PPage PPage PPage PPage PPage PPage PPage PPage
wait_for '^-- output \(more below: PgDn\)' "the output panel scrolled back"

# a resize redraws at the new size
T resize-window -t ks -x 100 -y 30
wait_for '\| 100x30 \|' "the status bar at 100x30"
wait_cmdline '^kinestat> *$'
[ "$(screen | wc -l)" -le 30 ] || fail "the screen has more than 30 lines after the resize"
wait_for 'RL +30\.0 +0\.8408 +21\.210' "the corners panel after the resize"

# Ctrl-C stops a long command and keeps the model
keys 'while true do end' Enter
wait_for 'kinestat> while true do end' "the running line"
keys C-c
wait_for 'interrupted' "the interrupt message"
wait_cmdline '^kinestat> *$'
wait_for 'FL +30\.0 +0\.8703 +22\.721' "the model intact after Ctrl-C"
# a second Ctrl-C at an empty prompt does not end the session
keys C-c
wait_for 'nothing runs' "Ctrl-C at an empty prompt"
keys 'corner 3.0' Enter
wait_for 'roll +3\.01[0-9]* deg' "a command after the Ctrl-Cs"
# an error goes to the message line, the session goes on
keys 'set front.N99 1 2 3' Enter
wait_for 'error: .*unknown hardpoint' "an error on the message line"
# a mistyped command: said so, once on the message line and once in the
# output panel (the history keeps errors: tests/pty/scrollback.sh)
keys 'cornr 3' Enter
wait_for "^error: unknown command 'cornr'; did you mean 'corner'\\? \\(help lists them\\)" "the mistyped command"
wait_in 'above 1' "^error: unknown command 'cornr'" "the mistyped command on the message line"
[ "$(grep -c "unknown command 'cornr'" "$tmp/screen")" = 2 ] || fail "the mistyped command's error is not shown twice (message line, output panel): $(grep -c "unknown command 'cornr'" "$tmp/screen")"
# a vehicle file that is not data: an error line, nothing happens, the model stays
keys "load $tmp/evil.lua" Enter
wait_for "error: .*'os' is not available in a vehicle file" "the refused vehicle file"
[ -e "$tmp/marker" ] && fail "the vehicle file ran a program"
wait_for 'FL +30\.0 +0\.8703 +22\.721' "the model after the refused load"
# quit with unsaved changes asks: n stays, y leaves
keys 'quit' Enter
wait_for 'the model differs from vehicles/zhou2020\.lua .*leave without saving\? \(y/n\)' "quit asks"
keys n
wait_for 'staying' "n: the session goes on"
keys 'quit' Enter
wait_for 'leave without saving\? \(y/n\)' "quit asks again"
keys y
ended one 0

# ---- session 2: the history was kept; vi keys ----------------------------------
grep -q '^set front.N3 1401.5 420 700$' "$tmp/history" || fail "the history file lacks the set line"
echo 'set editing-mode vi' > "$tmp/inputrc"
start two
wait_for 'kinestat> *$' "the prompt of the second session"
keys Escape k
wait_cmdline '^kinestat> quit'
keys k
wait_cmdline "^kinestat> load $tmp/evil.lua"
keys k
wait_cmdline '^kinestat> cornr 3'
keys k
wait_cmdline '^kinestat> set front\.N99 1 2 3'
keys Escape 0 D
wait_cmdline '^kinestat> *$'
keys i 'quit' Enter
ended two 0
: > "$tmp/inputrc"

# ---- session 3: Ctrl-D leaves; a fatal signal restores the terminal -------------
start three
wait_for 'kinestat> *$' "the prompt"
keys C-d
ended three 0
# os.exit() from a Lua line: the terminal is restored by the atexit hook
start osexit
wait_for 'kinestat> *$' "the prompt"
keys 'os.exit(3)' Enter
ended osexit 3
# a terminal far too small, then big again: no crash, the dashboard comes back
start small
wait_for 'kinestat> *$' "the prompt"
T resize-window -t ks -x 20 -y 4
wait_cmdline '^kinestat>'
T resize-window -t ks -x 120 -y 40
wait_for '\| 120x40 \|' "the status bar after the tiny terminal"
keys 'quit' Enter
ended small 0
for sig in TERM SEGV; do
  start "sig$sig"
  wait_for 'kinestat> *$' "the prompt"
  wait_file "$tmp/sig$sig.pid"
  kill -"$sig" "$(cat "$tmp/sig$sig.pid")"   # the workbench itself (sh -c exec)
  case $sig in TERM) want=143;; SEGV) want=139;; esac
  ended "sig$sig" "$want"
done

# ---- session 4: --plain in a terminal: readline, plain output, no dashboard ----
args=--plain
start plain
wait_for '^kinestat> *$' "the plain prompt"
[ "$(T display -p -t ks '#{alternate_on}')" = 0 ] || fail "--plain: the dashboard took the screen"
keys 'corner 3.0' Enter
wait_for '^  RR +3322\.2851  N$' "the plain table (its last rows)"
keys 'cor' Tab
wait_cmdline '^kinestat> corner +$'
keys C-c
wait_for '\^C \(quit or Ctrl-D leaves\)' "Ctrl-C at the plain prompt"
keys 'while true do end' Enter
wait_for '^kinestat> while true do end' "the running line"
keys C-c
wait_for 'interrupted' "Ctrl-C stops the plain chunk"
keys 'quit' Enter
ended plain 0
args=""

# ---- session 5: the workbench chapter's screen is the dashboard's (100x34) -------
start readme
T resize-window -t ks -x 100 -y 34
wait_for '\| 100x34 \|' "the status bar at 100x34"
keys 'set front.N3 1401.5 420 700' Enter
wait_for 'changed: set front\.N3' "the change"
keys 'corner 3.0' Enter
wait_for '^done: corner 3\.0' "the corner"
awk '/^```text$/ && !n { n = 1; on = 1; next } on && /^```$/ { exit } on' man/guide/workbench.md > "$tmp/readme.want"
# the dashboard's own rows to the letter (panels, rule, message, status, command
# line); of the output panel (the table renderer's text) its first lines
mine() { awk -v n="$(wc -l < "$1")" 'NR <= 26 || NR > n - 3'; }
mine "$tmp/readme.want" < "$tmp/readme.want" > "$tmp/readme.want.mine"
# (polled, as every wait here: a busy machine may show the screen mid-redraw)
i=0
while [ $i -lt 100 ]; do
  screen | sed 's/ *$//' > "$tmp/readme.got"
  mine "$tmp/readme.got" < "$tmp/readme.got" > "$tmp/readme.got.mine"
  cmp -s "$tmp/readme.want.mine" "$tmp/readme.got.mine" && break
  sleep 0.1; i=$((i + 1))
done
cmp -s "$tmp/readme.want.mine" "$tmp/readme.got.mine" || { fail "man/guide/workbench.md's dashboard differs from the screen:"; diff "$tmp/readme.want.mine" "$tmp/readme.got.mine" | head -60; }
[ "$(wc -l < "$tmp/readme.want")" = 34 ] || fail "man/guide/workbench.md's screen is not 34 lines"
keys 'quit!' Enter   # (the changes unsaved: quit! asks nothing)
ended readme 0

# ---- session 6: long lines wrap (output panel), long messages show their end -----
# (the tables are at most 80 columns: a long line of Lua's wraps, indented by two)
printf 'help corner\n' | "$KS" vehicles/zhou2020.lua > "$tmp/plain.txt" 2>&1
last=$(tail -n 1 "$tmp/plain.txt" | awk '{ print $NF }')
long="$(awk 'BEGIN { for (i = 0; i < 40; i++) printf "word%d ", i }')the-end"
start wrap
T resize-window -t ks -x 80 -y 40
wait_for '\| 80x40 \|' "the status bar at 80x40"
keys "print(\"$long\")" Enter
wait_for '^Lua: done' "the long line printed"
wait_for '^  word[0-9]' "indented continuation rows"
wait_in joined "^$(literal "$long") *\$" "the long line, wrapped and whole"
# at 80x24 (3 rows of output) PgDn and PgUp scroll by screen rows
T resize-window -t ks -x 80 -y 24
wait_for '\| 80x24 \|' "the status bar at 80x24"
keys 'print(kinestat.commands.corner.help)' Enter
wait_for '^Lua: done' "corner's description printed at 80x24"
wait_in top '^kinestat> print\(kinestat' "the description from its start"
wait_for '^-- output \(more below: PgDn\)' "the output panel's rule at 80x24"
keys NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage NPage
wait_for '^-- output \(PgUp scrolls back\)' "the output panel at its end"
wait_in 'above 2' "$(literal "$last") *\$" "the description's last row at the panel's bottom"
row=$(screen | top | sed 's/ *$//')
keys PPage   # back by a page of rows - 1 screen rows: the top row goes to the bottom
wait_in 'above 2' "^$(literal "$row") *\$" "after one PgUp the top row at the bottom"
wait_for '^-- output \(more below: PgDn\)' "the output panel scrolled back"
keys NPage
wait_in 'above 2' "$(literal "$last") *\$" "after one PgDn the last row again"
# a long error: the message line takes two rows and ends with the message's end
keys "load $tmp/evil.lua" Enter
wait_in 'above 1' 'dofile or debug\) *$' "the end of the long error on the message line"
wait_in 'above 3' "^error: .*'os' is not" "the start of the long error on the message line"
wait_for '^-- output' "the output panel's rule under a long message"
# longer than three rows: the last row shows the end after "..."
keys 'error(("word "):rep(60) .. "the-very-end")' Enter
wait_in 'above 1' '^  \.\.\..* word the-very-end *$' "the shortened message's end"
wait_in 'above 3' '^error: .*word word' "the shortened message's start"
# a short message again takes one row
keys 'corner 3.0' Enter
wait_in 'above 1' '^done: corner 3\.0' "the short message"
screen | above 2 | head -1 | grep -q 'word' && fail "the long message's rows are still shown"
keys 'quit' Enter
ended wrap 0

[ "$fails" = 0 ] && echo "pty workbench: all checks passed"
[ "$fails" = 0 ]
