#!/bin/sh
# tests/cli/defect04_ctrl_c_loader.sh - Ctrl-C stops a vehicle file that is
# loading (the interrupt reaches the loader's Lua state, not only the
# workbench's).  Two files that would run to their 3 s limit (or, before
# the fix, for ever), one in the VM, one in the sandbox's table.sort; the
# message tells which stopped them.  The SIGINT comes from the tests' hook
# (man/guide/contributing.md: the tests' hooks) at the loaded file's 2nd look at its clock,
# on the real signal path (the workbench's handler); the vehicle given on
# the command line loads before the hook is armed.  Bounded by timeout.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect04
BIG='local s = "x"; for i = 1, 24 do s = s .. s end; local b = ("y" .. s):sub(2)'
{ echo "$BIG; while true do local _ = (s == b) end"; cat "$V"; } > "$T/strings.lua"
{ echo "table.sort(setmetatable({}, {__len = function() return 2^31 - 2 end, __index = tostring}))"; cat "$V"; } > "$T/sort.lua"
for f in strings sort; do
  printf 'load %s\nprint("K=" .. kinestat.show("corners").corners.FL.K)\n' "$T/$f.lua" > "$T/in"
  expect_exit 1 env KINESTAT_TEST_INTERRUPT_AT=2 timeout 60 "$KS" "$V" < "$T/in"
  expect_err_match "^kinestat: $T/$f.lua(:1)?: interrupted \(Ctrl-C\) while the vehicle file ran"
  grep -q 'runs too long' /tmp/ks_err.$$ && fail "$f: ran to its limit instead: $(err)"
  expect_out_match '^K=22\.187'
done
finish
