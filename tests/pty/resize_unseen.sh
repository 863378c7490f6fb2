#!/bin/sh
# tests/pty/resize_unseen.sh - a resize the workbench is not told of (a
# SIGWINCH lost: one that came while curses was setting up, before its
# handler was there, was how tests/pty/workbench.sh's session of the guide's screen now and
# then found a dashboard drawn for the old size): the dashboard looks at the
# terminal's size each time it wakes (every 0.25 s) and redraws at the new
# one.  tests/pty/quiet_resize runs kinestat on a terminal of its own and
# changes its size without a SIGWINCH.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux cc
. tests/tmux.sh
cc -O -o "$tmp/quiet_resize" tests/pty/quiet_resize.c || { echo "     FAIL: tests/pty/quiet_resize.c does not build"; exit 1; }
wrap="$tmp/quiet_resize 30 90"
start unseen
wait_for '\| 120x40 \|' "the status bar at the first size"
wait_file "$tmp/unseen.pid"
kill -USR1 "$(cat "$tmp/unseen.pid")"   # quiet_resize (sh -c exec), kinestat's parent
wait_for '\| 90x30 \|' "the status bar after the unannounced resize"
# the status bar on the 29th row (the command line on the 30th), no row wider than 90
wait_in 'sed -n 29p' '\| 90x30 \|' "the 29th row (the status bar above the command line)"
long=$(screen | head -30 | sed 's/ *$//' | awk 'length($0) > 90' | head -1)
[ -z "$long" ] || fail "a row wider than 90 columns after the resize: $long"
# a chart drawn in the terminal right after it is sized for the new screen (its
# record's size: 90 columns), not for the 120 columns the workbench started in
keys 'r = kinestat.plot("travel", "FL", -10, 10, 10, "to", "terminal"); print("chart " .. r.size[1] .. " columns")' Enter
wait_for '^chart 90 columns' "the chart's width after the resize"
keys 'corner 3.0' Enter
wait_for '^done: corner 3\.0' "a command after the resize"
keys 'quit' Enter
ended unseen 0
[ "$fails" = 0 ] && echo "pty resize_unseen: all checks passed"
[ "$fails" = 0 ]
