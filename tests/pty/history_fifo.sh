#!/bin/sh
# tests/pty/history_fifo.sh - a history file that is a FIFO (or anything but
# a regular file) is neither read nor written: the workbench starts, says so
# once, and ends, where reading the FIFO blocked its start for ever (and
# writing it, its end); a regular history file is still read and kept.
# Every wait polls the screen in a bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux mkfifo
. tests/tmux.sh
mkfifo "$tmp/fifo"
for mode in --plain dashboard; do
  args=""; [ "$mode" = --plain ] && args=--plain
  name=h${mode#--}
  start "$name" KINESTAT_HISTORY="$tmp/fifo"
  wait_for "history: $(literal "$tmp/fifo") is not a regular file: the history is neither read nor kept" \
    "$mode: the history's note"
  wait_cmdline 'kinestat> *$'
  keys 'print(string.format("K FL %.3f", kinestat.show("corners").corners.FL.K))' Enter
  wait_for '^K FL 22\.187' "$mode: a command after the note"
  keys 'quit' Enter
  ended "$name" 0
  [ -p "$tmp/fifo" ] || fail "$mode: the FIFO was replaced"
  T kill-server 2>/dev/null
done
# a regular history file: read at the start (Up brings its line back), kept at the end
printf 'show vehicle\n' > "$tmp/hist"
args=--plain
start hreg KINESTAT_HISTORY="$tmp/hist"
wait_cmdline 'kinestat> *$'
keys Up
wait_cmdline 'kinestat> show vehicle *$'
keys C-u 'select FR' Enter
wait_for 'select FR' "a command with a regular history"
keys 'quit' Enter
ended hreg 0
grep -q '^select FR$' "$tmp/hist" || fail "the regular history file did not keep 'select FR': $(cat "$tmp/hist")"
finish
