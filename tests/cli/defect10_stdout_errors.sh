#!/bin/sh
# tests/cli/defect10_stdout_errors.sh - output that cannot be written (a
# full disk: /dev/full; a closed standard output) is an error: said on
# stderr, exit status 1, in batch runs, studies and the line mode alike.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect10
[ -w /dev/full ] || { echo "skip: no /dev/full"; exit 77; }
expect_exit 1 sh -c "\"$KS\" -v \"$V\" --json -e 'show vehicle' > /dev/full"
expect_err_match '^kinestat: cannot write to standard output: No space left on device$'
expect_exit 1 sh -c "\"$KS\" -v \"$V\" -e 'analyze 3' -e 'show vehicle' > /dev/full"
[ "$(err | grep -c 'cannot write to standard output')" = 1 ] || fail "said $(err | grep -c 'cannot write') times, want once"
expect_exit 1 sh -c "\"$KS\" -v \"$V\" -e 'show vehicle' >&-"
expect_err_match '^kinestat: cannot write to standard output: Bad file descriptor$'
expect_exit 1 sh -c "\"$KS\" -v \"$V\" -e 'print(1)' > /dev/full"
expect_err_match '^kinestat: cannot write to standard output'
printf 'print("from a study")\n' > "$T/study.lua"
expect_exit 1 sh -c "\"$KS\" -v \"$V\" -s \"$T/study.lua\" > /dev/full"
expect_err_match '^kinestat: cannot write to standard output'
expect_exit 1 sh -c "printf 'show vehicle\\n' | \"$KS\" \"$V\" > /dev/full"
expect_err_match '^kinestat: cannot write to standard output'
expect_exit 1 sh -c "\"$KS\" --help > /dev/full"
# a closed standard output is never taken by a file kinestat opens: the
# table does not end up in the saved vehicle file
expect_exit 1 sh -c "\"$KS\" -v \"$V\" -e 'save $T/saved.lua' >&-"
grep -q 'saved to' "$T/saved.lua" && fail "the output went into the saved file"
expect_exit 0 "$KS" -v "$T/saved.lua" -e 'show vehicle'
expect_out_match '^mass +1000\.0000 +kg$' 
finish
