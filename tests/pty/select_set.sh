#!/bin/sh
# tests/pty/select_set.sh - set honours the dashboard's selection: with
# front selected (as the status bar says from the start) set strut_upper
# dz=20 moves front.strut_upper, with FL selected only FL's; Tab completes
# the selected axle's points by their bare names.  In a real terminal
# (tmux); every wait polls the screen in a bounded loop.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh

start selset
wait_for 'kinestat> *$' "the prompt"
wait_for 'selected front \|' "the status bar's selection"
wait_for ' N3 +strut_upper +1401\.500 +420\.000 +672\.000' "N3 as the vehicle file gives it"
# Tab: the bare names of the selected axle's points
keys 'set strut_u' Tab
wait_cmdline '^kinestat> set strut_upper $'
keys C-u 'set N5' Tab Tab
wait_for '^  N51  N52 *$' "Tab lists the selected axle's N51 and N52"
keys C-u 'set strut_upper dz=20' Enter
wait_for '^changed: set front\.strut_upper dz=20 \(to 1401\.5 420 692\)' "set moved front.strut_upper"
wait_for ' N3 +strut_upper +1401\.500 +420\.000 +692\.000' "N3 moved 20 mm up in the hardpoints panel"
grep -q 'POINT must be' "$tmp/screen" && fail "the bare name was refused"
# select FR: the panel shows FR, set moves FR alone
keys 'select FR' Enter
wait_for 'selected FR \|' "FR selected"
wait_for 'hardpoints corner FR' "the FR panel"
keys 'set N3 dz=-20' Enter
wait_for '^changed: set FR\.N3 dz=-20 \(to 1401\.5 -420 672\)' "set moved FR.N3 only"
wait_for ' N3 +strut_upper +1401\.500 +-420\.000 +672\.000' "FR's N3 back down"
keys 'select FL' Enter
wait_for 'hardpoints corner FL' "the FL panel"
wait_for ' N3 +strut_upper +1401\.500 +420\.000 +692\.000' "FL's N3 still up"
keys 'undo' Enter 'undo' Enter
wait_for ' N3 +strut_upper +1401\.500 +420\.000 +672\.000' "undo twice: FL's N3 as it was"
# an anti-roll bar taken away and given again in the workbench, with undo:
# the elastic vehicle's front bar, 1365.4 N m/deg at the wheels (the
# roll stiffness panel's bar column, analyze's bar_Nm_per_deg)
T resize-window -t ks -x 200 -y 60
wait_for '\| 200x60 \|' "the status bar at 200x60"
keys 'load vehicles/elastic_zhou2020.lua' Enter
wait_for 'front bar, tyres and bushings' "the elastic vehicle"
keys 'corner 3' Enter
wait_for 'front +1149\.2 +75\.4 +1365\.4( |$)' "the file's bar: 1365.4"
keys 'set front.antiroll_bar none' Enter
wait_for '^changed: set front\.antiroll_bar none' "the bar taken away"
keys 'corner 3' Enter
wait_for 'front +[0-9.]+ +[0-9.]+ +0\.0( |$)' "no front bar"
keys 'select front' Enter 'set antiroll_bar pivot 1200 560 230 arm 1380 560 240 link 1380 600 400 rate 20' Enter
wait_for '^changed: set front\.antiroll_bar pivot 1200 560 230 arm 1380 560 240 link 1380 600 400 rate 20' "the bar given again (a bare name: the selection's)"
keys 'corner 3' Enter
wait_for 'front +1149\.2 +75\.4 +1365\.4( |$)' "the bar given again: 1365.4"
keys 'undo' Enter 'corner 3' Enter
wait_for 'front +[0-9.]+ +[0-9.]+ +0\.0( |$)' "undo: no front bar again"
keys 'quit!' Enter
ended selset 0
[ "$fails" = 0 ] && echo "pty select_set: all checks passed"
[ "$fails" = 0 ]
