#!/bin/sh
# tests/pty/scrollback.sh - an error in the dashboard is said on the message
# line and kept in the output panel's history, in the error colour, after
# the command line it answers: the next command's message takes the message
# line, not the error (PgUp finds it), at 80x24 and at 120x40; an error
# longer than the message line's three rows is whole in the history. And
# the import of a Chrono vehicle shows each label on the row of its value.
# Every wait polls the screen in a bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
# the row holding TEXT as the screen shows it, with its colours (SGR sequences)
colours_of() { T capture-pane -p -e -t ks | grep -F -- "$1" | head -1; }
# scroll KEY: PgUp or PgDn once, waiting until the output panel's first row
# changes; 1 when it never does (the panel was at that end: PgDn is pressed
# only while the rule says there is more below)
scroll() {
  prev=$(screen | top)
  keys "$1"
  i=0
  while [ $i -lt 150 ]; do
    [ "$(screen | top)" != "$prev" ] && return 0
    sleep 0.1; i=$((i + 1))
  done
  return 1
}
# the message line, its rows joined (a long message wraps onto three)
msg() { above 3 | joined | tail -1; }
# back until REGEX shows in the output panel (at most 20 pages)
back_to() {
  n=0
  while [ $n -lt 20 ] && ! screen | grep -Eq -- "$1"; do scroll PPage || break; n=$((n + 1)); done
  wait_for "$1" "$2"
}

for size in 80x24 120x40; do
  w=${size%x*}; h=${size#*x}
  start "s$w"
  T resize-window -t ks -x "$w" -y "$h"
  wait_for "\\| ${w}x${h} \\|" "the status bar at $size"
  wait_for 'kinestat> *$' "the prompt"
  # a command that fails: the message line, and the output panel under its line
  keys 'set front.N3 1 2 3 dz=20' Enter
  msg="error: set front.N3: give X Y Z or dx=, dy=, dz=, not both"
  wait_in msg "^$(literal "$msg") *\$" "$size: the error on the message line"
  wait_in joined "^kinestat> set front.N3 1 2 3 dz=20 *\$" "$size: the line typed, in the output panel"
  screen | joined | grep -A1 '^kinestat> set front.N3 1 2 3 dz=20' | tail -1 | grep -Eq "^$(literal "$msg") *\$" ||
    fail "$size: the error is not in the output panel under its line: $(screen | joined | grep -A1 '^kinestat> set front.N3')"
  colours_of "kinestat> set front.N3" | grep -q '31m' && fail "$size: the command line's row is in the error colour"
  # (the output panel's row: the one above the message line's)
  T capture-pane -p -e -t ks | grep -F -A1 -- "kinestat> set front.N3 1 2 3 dz=20" | tail -1 > "$tmp/errrow"
  grep -q 'error: set front.N3: give' "$tmp/errrow" && grep -q '31m' "$tmp/errrow" ||
    fail "$size: the error's row in the output panel is not in the error colour: $(cat -v "$tmp/errrow")"
  # the next command: its message takes the message line; the error stays in the history
  keys 'select FR' Enter
  wait_in msg '^done: select FR *$' "$size: the next command's message"
  back_to "^$(literal "${msg%% not*}")" "$size: the error in the history after the next command (PgUp)"
  # (the error on the panel's top row: one PgUp more shows its line above it)
  screen | grep -q '^kinestat> set front\.N3 1 2 3 dz=20' || scroll PPage
  screen | joined | grep -A1 '^kinestat> set front.N3 1 2 3 dz=20' | tail -1 | grep -Eq "^$(literal "$msg") *\$" ||
    fail "$size: the error is not under its line in the history: $(screen | joined | grep -A1 '^kinestat> set front.N3')"
  while screen | grep -q '^-- output (more below: PgDn)'; do scroll NPage || break; done
  # a failed load: its error in the history too; the model stays
  keys 'load /nonexistent/car.lua' Enter
  wait_in msg '^error: /nonexistent/car\.lua: cannot open the vehicle file' "$size: the failed load's message"
  screen | joined | grep -A1 '^kinestat> load /nonexistent/car\.lua' | tail -1 | grep -q '^error: /nonexistent/car\.lua: cannot open' ||
    fail "$size: the load's error is not under its line"
  keys 'undo' Enter   # (nothing to undo: a second error)
  wait_in msg '^error: undo: nothing to undo' "$size: undo's error"
  keys 'select FL' Enter
  wait_in msg '^done: select FL *$' "$size: select FL"
  # (in the history: the error is there after two more commands; the page
  # that shows it may begin with it, its command line on the page above)
  back_to '^error: /nonexistent/car\.lua: cannot open the vehicle file' "$size: the failed load's error in the history"
  while screen | grep -q '^-- output (more below: PgDn)'; do scroll NPage || break; done
  wait_for 'FL +30\.0 +0\.8600 +22\.187|roll centre front|hardpoints' "$size: the panels after the failed load"
  # a Lua error: its message, then its traceback, in the history
  keys 'error("boom-" .. 6 * 7)' Enter
  wait_in msg '^error: .*boom-42' "$size: the Lua error's message"
  wait_in joined '^error: .*boom-42' "$size: the Lua error"
  [ "$(screen | joined | grep -c '^error: .*boom-42')" = 2 ] || fail "$size: the Lua error not in the output panel and on the message line"
  keys 'quit' Enter
  ended "s$w" 0
done

# an error longer than the message line's three rows (at 120 columns): the
# message line shows its start and its end, the history all of it, wrapped
start long
keys 'error(("word "):rep(80) .. "the-very-end")' Enter
wait_in msg '^error: .*word word \.\.\..* word the-very-end *$' "the long error's start and end on the message line"
words=$(awk 'BEGIN { for (i = 0; i < 80; i++) printf "word "; printf "the-very-end" }')
wait_in joined "^error: .*:1: $words *\$" "the long error whole in the output panel"
keys 'quit' Enter
ended long 0

# the import of a Chrono vehicle of two alike axles: each axle a section,
# each label on the row of its value (the record: tests/cli/import_table.sh)
for size in 80x24 120x40; do
  w=${size%x*}; h=${size#*x}
  start "i$w"
  T resize-window -t ks -x "$w" -y "$h"
  wait_for "\\| ${w}x${h} \\|" "the status bar at $size"
  keys 'import chrono tests/data/chrono/vehicle/Vehicle_DoubleWishbone.json tyre_radius=300' Enter
  wait_in msg '^changed: import chrono ' "$size: the import"
  screen > "$tmp/seen"
  while screen | grep -q '^-- output (more below: PgDn)'; do scroll NPage || break; screen >> "$tmp/seen"; done
  [ "$(grep -Ec '^    spring rate +30\.0000 +N/mm *$' "$tmp/seen")" -ge 2 ] || fail "$size: the spring rate's label and value not on one row"
  [ "$(grep -Ec '^    file +tests/data/chrono/DoubleWishbone\.json *$' "$tmp/seen")" -ge 2 ] || fail "$size: the file's label and value not on one row"
  grep -Eq '^    template \+ offset = vehicle +-1440\.0000 +0\.0000 +300\.0000 +mm *$' "$tmp/seen" || fail "$size: the rear offset's row"
  grep -Eq '^    (spring rate|kinestat type|rate from) *$' "$tmp/seen" && fail "$size: a label alone on its row: $(grep -E '^    (spring rate|kinestat type|rate from) *$' "$tmp/seen" | head -1)"
  keys 'quit!' Enter
  ended "i$w" 0
done

[ "$fails" = 0 ] && echo "pty scrollback: all checks passed"
[ "$fails" = 0 ]
