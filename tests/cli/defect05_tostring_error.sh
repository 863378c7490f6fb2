#!/bin/sh
# tests/cli/defect05_tostring_error.sh - an error in __tostring while a Lua
# line's result is printed fails the line (exit 1 in a batch run, the lines
# after it not run), with a message, never "(null)".
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect05
expect_exit 1 "$KS" -v "$V" -e 'setmetatable({}, {__tostring = function() error("x") end})' -e 'print("continued")'
expect_err_match '^kinestat: stdin:1: x$'
out | grep -q continued && fail "the batch went on after the failed line"
expect_exit 1 "$KS" -v "$V" -e 'setmetatable({}, {__tostring = function() error({}) end})'
expect_err_match '^kinestat: \(error object is a table value\)$'
err | grep -q '(null)' && fail "(null) in the message"
# the same in the workbench's line mode: an error line, status 1, the session goes on
printf '%s\n' 'setmetatable({}, {__tostring = function() error("bad tostring") end})' 'print("goes on")' > "$T/in"
expect_exit 1 "$KS" "$V" < "$T/in"
expect_err_match 'stdin:1: bad tostring'
expect_out_match '^goes on$'
finish
