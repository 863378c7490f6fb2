#!/bin/sh
# tests/cli/defect07_pipe_unfinished.sh - the input of the line mode ending
# inside a Lua chunk is an error: Lua's message (the line and what is
# missing), nothing of the chunk run, exit status 1.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect07
printf 'for i=1,3 do\nprint(i)\n' > "$T/in"
expect_exit 1 "$KS" "$V" < "$T/in"
expect_err_match "^kinestat: stdin:2: 'end' expected \(to close 'for' at line 1\) near <eof> \(the input ended inside this Lua chunk: it did not run\)$"
[ -z "$(out)" ] || fail "part of the chunk ran: $(out)"
# a finished chunk before it still runs
printf 'print("first")\nif true then\n' > "$T/in"
expect_exit 1 "$KS" "$V" < "$T/in"
expect_out_match '^first$'
expect_err_match "'end' expected near <eof> \(the input ended inside this Lua chunk"
finish
