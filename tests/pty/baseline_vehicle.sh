#!/bin/sh
# tests/pty/baseline_vehicle.sh - a pinned baseline and another vehicle in
# the dashboard, where someone can answer: loading another file (a command
# or a Lua line) or importing a Chrono vehicle asks on the message line
# whether to keep the baseline; n (or Esc) clears it, the Δ columns go and
# the status bar no longer says "baseline pinned"; y keeps it, the Δ then
# compare the two cars (FL's dK = 22.1871 - the MacPherson front's K, from
# the batch JSON); the live model's own file loaded again asks nothing and
# keeps it; --plain in a terminal asks on a line of its own. (Batch and Lua,
# where no one is asked: tests/cli/baseline_vehicle.sh.)
# Every wait polls the screen in a bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
msg() { above 3 | joined | tail -1; }
# the screen with a table's wrapped texts (continuation rows at column 34)
# joined to their first row, runs of spaces squeezed
tjoined() { awk 'NR > 1 && substr($0, 1, 33) ~ /^ *$/ && substr($0, 34, 1) ~ /[^ ]/ { sub(/^ +/, ""); prev = prev " " $0; next }
  NR > 1 { print prev } { prev = $0 } END { print prev }' | tr -s ' '; }
kmac=$("$KS" -v vehicles/macpherson.lua --json -e 'show corners' | sed -n 's/.*"FL":{[^}]*"K":\([0-9.]*\).*/\1/p')
[ -n "$kmac" ] || fail "no K of the MacPherson front from the batch"
dk=$(awk -v k="$kmac" 'BEGIN { printf "%+.3f", 22.1871 - k }')

start bv
wait_for 'FL +30\.0 +0\.8600 +22\.187' "the paper's FL K"
keys 'baseline' Enter
wait_for 'baseline pinned \|' "the status bar's baseline pinned"
wait_for 'K N/mm +dK' "the corners' dK column"
# another file: asked; n clears
keys 'load vehicles/macpherson.lua' Enter
wait_in msg '^a baseline is pinned \(as loaded from vehicles/zhou2020\.lua\): keep it to compare vehicles/macpherson\.lua, another vehicle, against it\? \(y/n\) *$' \
  "the question on the message line"
keys n
wait_in msg '^changed: load vehicles/macpherson\.lua *$' "the load done"
wait_in tjoined '^baseline cleared: it was as loaded from vehicles/zhou2020\.lua, another vehicle.s design \(baseline pins this one.s; undo brings it back\) *$' \
  "the record says the baseline was cleared"
gone() { # REGEX no longer on the screen (polled)
  i=0
  while [ $i -lt 150 ] && screen | grep -Eq -- "$1"; do sleep 0.1; i=$((i + 1)); done
  screen | grep -Eq -- "$1" && fail "$2"
}
gone 'baseline pinned \|' "the status bar still says baseline pinned"
gone 'K N/mm +dK' "the dK column after the baseline was cleared"
wait_for "FL +30\\.0 +0\\.9565 +$(printf '%.3f' "$kmac")" "the MacPherson front's K"
# pinned on the MacPherson car, the paper's loaded and kept (y): the Δ compare the two cars
keys 'baseline' Enter
wait_for 'baseline pinned \|' "pinned again"
keys 'load vehicles/zhou2020.lua' Enter
wait_in msg '^a baseline is pinned \(after load vehicles/macpherson\.lua\): keep it to compare vehicles/zhou2020\.lua, another vehicle, against it\? \(y/n\) *$' "asked again"
keys y
wait_in tjoined '^baseline kept \(after load vehicles/macpherson\.lua\), as asked: the changes are against another vehicle.s design *$' \
  "the record says it was kept"
wait_for 'baseline pinned \|' "still pinned"
wait_for "FL +30\\.0 +0\\.8600 +22\\.187 +$(literal "$dk") +on" "FL's dK against the MacPherson front ($dk)"
# the live model's file again: nothing asked, kept
keys 'load vehicles/zhou2020.lua' Enter
wait_in msg '^changed: load vehicles/zhou2020\.lua *$' "the same file loaded again, asked nothing"
wait_in tjoined '^baseline kept \(after load vehicles/macpherson\.lua\): the live model.s file loaded again *$' "kept"
wait_for 'baseline pinned \|' "pinned after the same file"
# a Chrono vehicle imported: asked; Esc clears
keys 'import chrono tests/data/chrono/vehicle/Vehicle_MacPherson.json tyre_radius=300' Enter
wait_in msg '^a baseline is pinned .*: keep it to compare tests/data/chrono/vehicle/Vehicle_MacPherson\.json, another vehicle, against it\? \(y/n\) *$' \
  "the import asks"
keys Escape
wait_in msg '^changed: import chrono ' "the import done"
gone 'baseline pinned \|' "pinned after the import of another vehicle"
# a Lua line that loads another vehicle into the live model: asked the same
keys 'baseline' Enter
wait_for 'baseline pinned \|' "pinned on the import"
keys 'kinestat.vehicle():load("vehicles/zhou2020.lua")' Enter
wait_in msg '^a baseline is pinned .*: keep it to compare vehicles/zhou2020\.lua, another vehicle, against it\? \(y/n\) *$' "the Lua line asks"
keys n
wait_in msg '^Lua: done *$' "the Lua line done"
gone 'baseline pinned \|' "pinned after the Lua load of another vehicle"
wait_for 'FL +30\.0 +0\.8600 +22\.187 +on' "the paper's FL, no dK"
keys 'quit!' Enter
ended bv 0

# --plain in a terminal asks too, on its own line: y keeps the baseline
args=--plain
start plain
wait_for '^kinestat> *$' "the plain prompt"
keys 'baseline' Enter
wait_for '^baseline pinned +yes' "pinned (plain)"
keys 'load vehicles/macpherson.lua' Enter
wait_for '^kinestat: a baseline is pinned \(as loaded from vehicles/zhou2020\.lua\): keep it to compare vehicles/macpherson\.lua,' \
  "the plain question"
keys y Enter
wait_in tjoined '^baseline kept \(as loaded from vehicles/zhou2020\.lua\), as asked: the changes are against another vehicle.s design *$' \
  "kept in the plain terminal"
keys 'quit!' Enter
ended plain 0
args=""

[ "$fails" = 0 ] && echo "pty baseline_vehicle: all checks passed"
[ "$fails" = 0 ]
