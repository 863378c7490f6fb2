#!/bin/sh
# tests/cli/defect04_ctrl_c_loader.sh - issue 15, defect 4: Ctrl-C stops a
# vehicle file that is loading (the interrupt reaches the loader's Lua state,
# not only the workbench's).  The workbench reads its lines from a FIFO and
# gets SIGINT (as Ctrl-C sends it) until it says the load was interrupted;
# the files would otherwise run to their 3 s limit (or, before the fix, for
# ever), so the message tells which stopped them.  Bounded by timeout.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
trap '' PIPE  # a workbench that died must not take the test with it
scratch defect04
BIG='local s = "x"; for i = 1, 24 do s = s .. s end; local b = ("y" .. s):sub(2)'
{ echo "$BIG; while true do local _ = (s == b) end"; cat "$V"; } > "$T/strings.lua"
{ echo "table.sort(setmetatable({}, {__len = function() return 2^31 - 2 end, __index = tostring}))"; cat "$V"; } > "$T/sort.lua"
for f in strings sort; do
  rm -f "$T/in"; mkfifo "$T/in"
  "$KS" "$V" < "$T/in" > "$T/out" 2> "$T/err" &
  pid=$!
  ( sleep 60; kill -KILL $pid 2>/dev/null ) & watchdog=$!
  exec 3> "$T/in"
  # once it has printed, its SIGINT handler is there
  printf 'print("ready")\n' >&3
  i=0
  while [ $i -lt 150 ] && ! grep -q '^ready' "$T/out"; do sleep 0.1; i=$((i + 1)); done
  printf 'load %s\n' "$T/$f.lua" >&3
  i=0
  while [ $i -lt 100 ] && ! grep -q 'interrupted' "$T/err"; do
    kill -INT $pid 2>/dev/null
    sleep 0.1; i=$((i + 1))
  done
  printf 'print("K=" .. kinestat.show("corners").corners.FL.K)\n' >&3 2>/dev/null
  exec 3>&-
  wait $pid
  rc=$?
  kill $watchdog 2>/dev/null
  [ "$rc" = 137 ] && fail "defect 4: $f: the workbench still ran after 60 s"
  grep -Eq "^kinestat: $T/$f.lua(:1)?: interrupted \(Ctrl-C\) while the vehicle file ran" "$T/err" \
    || fail "defect 4: $f: not interrupted by Ctrl-C: $(cat "$T/err")"
  grep -q 'runs too long' "$T/err" && fail "defect 4: $f: ran to its limit instead: $(cat "$T/err")"
  grep -q '^K=22\.187' "$T/out" || fail "defect 4: $f: the model did not stay as it was: $(cat "$T/out")"
done
finish
