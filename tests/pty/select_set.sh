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
keys 'quit!' Enter
ended selset 0
[ "$fails" = 0 ] && echo "pty select_set: all checks passed"
[ "$fails" = 0 ]
