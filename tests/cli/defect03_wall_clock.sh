#!/bin/sh
# tests/cli/defect03_wall_clock.sh - counting instructions does not bound
# time when one instruction works on 16 MiB strings (== compares them byte
# by byte, upper copies them).  A vehicle file has a wall-clock limit too
# (checked every 100 instructions), and the string functions are charged for
# the bytes they handle.  Bounded by timeout; the assertion is the refusal
# and its message.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect03
# the product's own limit (tests/lib.sh turns it off for the other tests):
# each file below would run for ever, so it trips on any machine
export KINESTAT_TEST_LOAD_MS=3000
# two equal strings of 16 MiB that are not the same object
BIG='local s = "x"; for i = 1, 24 do s = s .. s end; local b = ("y" .. s):sub(2)'
{ echo "$BIG; while true do local _ = (s == b) end"; cat "$V"; } > "$T/eq.lua"
expect_exit 1 timeout 60 "$KS" -v "$T/eq.lua" -e 'show vehicle'
[ "$got" = 124 ] && fail "== on 16 MiB strings ran for 60 s"
expect_err_match "^kinestat: $T/eq.lua(:1)?: the vehicle file runs too long \(more than 3 s\)"
# upper on 8 MiB, over and over: the bytes count
{ echo 'local s = "x"; for i = 1, 23 do s = s .. s end; while true do local _ = s:upper() end'; cat "$V"; } > "$T/upper.lua"
expect_exit 1 timeout 60 "$KS" -v "$T/upper.lua" -e 'show vehicle'
[ "$got" = 124 ] && fail "upper on 8 MiB ran for 60 s"
expect_err_match "^kinestat: $T/upper.lua(:1)?: the vehicle file runs too long"
# the workbench goes on with its model after such a file
printf 'load %s\nprint(kinestat.show("corners").corners.FL.K)\n' "$T/eq.lua" > "$T/in"
timeout 60 "$KS" "$V" < "$T/in" > "$T/out" 2> "$T/err"
grep -q 'runs too long (more than 3 s)' "$T/err" || fail "the workbench did not say the file runs too long: $(cat "$T/err")"
grep -q '^22\.187' "$T/out" || fail "the model changed: $(cat "$T/out")"
finish
