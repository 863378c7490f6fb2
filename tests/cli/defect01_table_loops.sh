#!/bin/sh
# tests/cli/defect01_table_loops.sh - the table functions of a vehicle file
# loop in C; a table whose __len says math.maxinteger (or a string-making
# __index) cannot keep them there for ever: they are charged against the
# limits like the VM's instructions.  Each case is bounded by timeout; the
# assertion is the refusal.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect01
# evil NAME LUA: the paper's vehicle after LUA
evil() { { printf '%s\n' "$2"; cat "$V"; } > "$T/$1.lua"; }
refused() { # refused NAME REGEX
  expect_exit 1 timeout 60 "$KS" -v "$T/$1.lua" -e 'show vehicle'
  [ "$got" = 124 ] && fail "$1: still runs after 60 s"
  expect_err_match "^kinestat: $T/$1.lua(:[0-9]+)?: $2"
  [ -z "$(out)" ] || fail "$1: printed a result"
}
BIG='setmetatable({}, {__len = function() return math.maxinteger end})'
evil remove "table.remove($BIG, 1)"
refused remove "the vehicle file runs too long"
evil insert "table.insert(setmetatable({}, {__len = function() return math.maxinteger - 1 end}), 1, 'x')"
refused insert "the vehicle file runs too long"
evil sort "table.sort(setmetatable({}, {__len = function() return 2^31 - 2 end, __index = tostring}))"
refused sort "the vehicle file runs too long"
# every t[i] the string "0" made in C (rawlen as __index): one byte a step
evil concat "table.concat(setmetatable({}, {__len = function() return math.maxinteger end, __index = rawlen}))"
refused concat "the vehicle file runs too long"
evil unpack "while true do table.unpack({}, 1, 100000) end"
refused unpack "the vehicle file runs too long"
# the functions still do what Lua's do
cat > "$T/ok.lua" <<EOS
local t = {5, 3, 9, 1}
table.sort(t)
table.insert(t, 1, 0)
table.insert(t, 7)
local r = table.remove(t, 2)
table.sort(t, function(a, b) return a > b end)
local p = table.pack(table.unpack(t))
NAME = table.concat(t, ",") .. "|" .. r .. "|" .. p.n
EOS
sed -e 's/^  name = "[^"]*"/  name = NAME/' "$V" >> "$T/ok.lua"
expect_exit 0 timeout 60 "$KS" -v "$T/ok.lua" --json -e 'show vehicle'
expect_out_match '"name":"9,7,5,3,0\|1\|5"'
finish
