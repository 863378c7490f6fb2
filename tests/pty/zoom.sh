#!/bin/sh
# tests/pty/zoom.sh - the output panel given the whole screen and back (F3
# and the zoom command), PgDn and PgUp by a page of it, and a chart in the
# terminal sized to it, at 80x24 and at 160x48, in a real terminal (tmux).
# Every wait polls the screen (or the layout the dashboard reports) in a
# bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh

# the output panel's rows under its rule, from the layout file
out_rows() { awk '/^output / { print $4 - 1 }' "$tmp/layout"; }
npanels() { grep -c '^panel:' "$tmp/layout"; }

start zoom "KINESTAT_LAYOUT=$tmp/layout"
wait_for 'kinestat> *$' "the prompt"
T resize-window -t ks -x 80 -y 24
wait_for '\| 80x24 \|' "the status bar at 80x24"
wait_in "cat $tmp/layout" '^screen 0 0 24 80$' "the layout at 80x24"
wait_for 'F3 output full' "the status bar names F3"
under=$(out_rows)
[ "$under" -le 6 ] || fail "80x24: the output panel under the panels has $under rows (want at most 6)"
[ "$(npanels)" -ge 1 ] || fail "80x24: no panels before the zoom"

# show screw FL: the paper's Table 4 figures, longer than the panel; F3
# gives the panel every row but the title, message, status and command
# line (24 - 5 = 19), PgDn shows its next page (18 rows on), PgUp the first
keys 'show screw FL' Enter
wait_for 'show screw FL' "the command's echo"
keys F3
wait_in "cat $tmp/layout" '^output 1 0 20 80$' "the output panel zoomed: 19 rows under its rule on row 1"
[ "$(npanels)" = 0 ] || fail "zoomed: panels are still drawn: $(cat "$tmp/layout")"
wait_for 'F3 panels back' "the status bar says how to come back"
wait_for '^kinestat> show screw FL' "the echo at the top of the zoomed panel"
wait_for 'v +velocity of the point at O +423\.7947 +-167\.2634 +2222\.1903 +mm/rad' "S_H's v (Table 4) in the zoomed panel"
grep -q 'wheel travel rate at P' "$tmp/screen" && fail "the end of show screw shows before PgDn (19 rows)"
keys PgDn
wait_for 'r_H\.S_H +wheel travel rate at P +3622\.3540 +mm/rad' "PgDn: the wheel travel rate (3622.354 / 3115.158 = 0.86, the motion ratio)"
wait_for 'r_s\.S_H +strut travel rate +3115\.1582 +mm/rad' "PgDn: the strut travel rate"
grep -q '^kinestat> show screw FL' "$tmp/screen" && fail "PgDn left the echo on the screen"
keys PgUp
wait_for '^kinestat> show screw FL' "PgUp: back to the first page"

# a chart in the zoomed panel: as wide as the screen, as tall as the panel
# less the echo's row (18), so that it shows whole at once
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner"
keys 'plot roll to terminal' Enter
wait_for '^done: plot roll to terminal' "the terminal chart"
wait_for '^kinestat> plot roll to terminal' "the chart's echo at the top (the newest entry from its start)"
wait_for '^size \(characters\) +80 +18 *$' "a chart of 80 x 18 characters (the zoomed panel's 19 rows less the echo)"
wait_for '^ +4 \+-+\+ 0\.006 *$' "the chart's top (roll 4 deg, pitch 0.006 deg)"
keys PgDn
wait_for 'roll \(deg\) \*\*\*G\*\*\* +pitch' "PgDn: the chart's key"
wait_for '^ +0 \+-+\+ 0 *$' "PgDn: the chart's bottom on the same page"

# F3 again: the panels back, the output panel as before; a chart drawn
# now is as tall as the zoomed panel (a 4-row slice would show no curve)
keys F3
wait_in "cat $tmp/layout" "^output [0-9]+ 0 $((under + 1)) 80\$" "the panels back: the output panel of $under rows again"
[ "$(npanels)" -ge 1 ] || fail "F3 did not put the panels back"
keys 'plot roll to terminal' Enter
wait_for '^done: plot roll to terminal' "the terminal chart under the panels"
keys F3
wait_for '^size \(characters\) +80 +18 *$' "under the panels too: 80 x 18, the size it has zoomed"
keys F3
wait_in "cat $tmp/layout" "^output [0-9]+ 0 $((under + 1)) 80\$" "F3: the panels back"

# the zoom command: on, off, and with no word turned over
keys 'zoom on' Enter
wait_in "cat $tmp/layout" '^output 1 0 20 80$' "zoom on"
keys 'zoom off' Enter
wait_in "cat $tmp/layout" "^output [0-9]+ 0 $((under + 1)) 80\$" "zoom off"
keys 'zoom' Enter
wait_in "cat $tmp/layout" '^output 1 0 20 80$' "zoom: turned over to on"

# at 160x48 the zoomed panel has 48 - 5 = 43 rows, a chart 42
T resize-window -t ks -x 160 -y 48
wait_in "cat $tmp/layout" '^output 1 0 44 160$' "the zoomed panel at 160x48"
keys 'plot roll to terminal' Enter
wait_for '^done: plot roll to terminal' "the chart at 160x48"
wait_for '^size \(characters\) +160 +42 *$' "a chart of 160 x 42 (the zoomed panel's 43 rows less the echo)"
keys 'zoom off' Enter
wait_in "cat $tmp/layout" '^output [0-9]+ 0 [0-9]+ 160$' "zoom off at 160x48"
[ "$(npanels)" -ge 1 ] || fail "160x48: no panels after zoom off"
rows=$(out_rows)
want=$((rows - 1)); [ "$want" -ge 20 ] || want=42   # the panel's less the echo, or the zoomed panel's
keys 'plot roll to terminal' Enter
wait_for '^done: plot roll to terminal' "the chart at 160x48 under the panels"
keys F3
wait_for "^size \\(characters\\) +160 +$want *\$" "a chart of 160 x $want under the panels ($rows rows)"
keys F3
keys 'quit!' Enter
ended zoom 0
[ "$fails" = 0 ] && echo "pty zoom: all checks passed"
[ "$fails" = 0 ]
