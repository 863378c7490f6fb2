#!/bin/sh
# tests/cli/json_lua.sh - under --json every line of standard output is one
# JSON value, whatever mix of commands and Lua made it: a value a Lua line
# gives back is its JSON (a record table, kinestat.corner(3), the command's
# own JSON byte for byte; nil null; {} an object; a sequence an array; NaN
# null); print's text goes to stderr, as print writes it, so that stdout
# holds JSON alone; in -e, in the workbench's lines from a pipe and in a
# study (-s).  They printed table text (kinestat.corner(3)), x, nil and
# "table: 0x..."; print then wrote JSON strings among the results.  Each
# line is read back by a strict JSON parser (tests/json.lua).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch json_lua

# parse FILE: each line of FILE decoded as JSON, else fail naming it
parse() {
  F=$1 "$KS" -s /dev/stdin <<'LUA' || fail "not a JSON value a line: $(head -c 400 "$1")"
local json = dofile("tests/json.lua")
local n = 0
for line in io.lines(os.getenv("F")) do
  n = n + 1
  local ok, e = pcall(json.decode, line)
  assert(ok, string.format("line %d is not JSON (%s): %s", n, e, line:sub(1, 120)))
end
assert(n > 0, "no line")
LUA
}

expect_exit 0 "$KS" -v "$V" --json -e 'corner 3' -e 'kinestat.corner(3)' -e 'print("x")' -e 'nil' -e '{}' \
  -e 'print("tab\tquote\" back\\ new\nline", 1, nil, true)' -e 'set front.N3 1401.5 420 700' \
  -e 'kinestat.show("corners").corners.FL.K' -e 'show corners' -e '1, "two", { 3, { 4 } }' -e 'undo' \
  -e '0/0, 1/0, 2^53, -0.5, math.maxinteger' -e '{ b = 1, a = { [2] = "y" }, [3] = false }' -e 'print()' \
  -e 'kinestat.vehicle()' -e 'local r = kinestat.corner(3); r.roll_deg = nil; r.extra = 1; return r'
out > "$T/e"
err > "$T/e.err"
parse "$T/e"
[ "$(wc -l < "$T/e")" = 19 ] || fail "$(wc -l < "$T/e") lines, want 19: $(head -c 600 "$T/e")"
# print's lines on stderr, as print writes them
printf 'x\ntab\tquote" back\\ new\nline\t1\tnil\ttrue\n\n' > "$T/e.want"
cmp -s "$T/e.err" "$T/e.want" || fail "print under --json: stderr $(od -c "$T/e.err" | head -5)"
# the record table is the command's JSON, byte for byte
[ "$(sed -n 1p "$T/e")" = "$(sed -n 2p "$T/e")" ] || fail "kinestat.corner(3) is not corner 3's JSON: $(sed -n 2p "$T/e" | head -c 200)"
T=$T "$KS" -s /dev/stdin <<'LUA' || fail "the values of the lines"
local json = dofile("tests/json.lua")
local L = {}
for line in io.lines(os.getenv("T") .. "/e") do L[#L + 1] = json.decode(line) end
-- Table 6: the cornering roll at 3 m/s^2
assert(string.format("%.4f", L[2].roll_deg) == "3.0526", L[2].roll_deg)
assert(L[3] == json.null, "nil: " .. tostring(L[3]))
assert(type(L[4]) == "table" and next(L[4]) == nil, "{}")
-- the moved K, as show corners says it (set's record is line 5)
assert(type(L[6]) == "number" and L[6] == L[7].corners.FL.K and math.abs(L[6] - 22.187) > 0.1, tostring(L[6]))
assert(L[8] == 1 and L[9] == "two" and L[10][1] == 3 and L[10][2][1] == 4, "1, 'two', {3, {4}}")
assert(L[12] == json.null and L[13] == json.null and L[14] == 2^53 and L[15] == -0.5, "0/0 1/0 2^53 -0.5")
assert(L[16] == math.maxinteger, tostring(L[16]))
LUA
# the keys: a table's sorted; a record's in the record's order, a key set
# to nil null, one added after it; a function or userdata its tostring
sed -n 17p "$T/e" | grep -Eq '^\{"3":false,"a":\{"2":"y"\},"b":1\}$' || fail "the table's keys: $(sed -n 17p "$T/e")"
sed -n 18p "$T/e" | grep -Eq '^"kinestat vehicle: Zhou, Kim & Choi 2020, Tables 1-3"$' || fail "a userdata: $(sed -n 18p "$T/e")"
sed -n 19p "$T/e" | grep -Eq '^\{"ay":3,"ax":0,"model":"paper","roll_deg":null,"pitch_deg":0\.00539.*,"extra":1\}$' ||
  fail "a record table changed: $(sed -n 19p "$T/e" | head -c 300)"
# a table that holds itself: an error, nothing half-written
expect_exit 1 "$KS" --json -e 'kinestat.emit(1)' -e 'local t = {} t.t = t return t'
[ "$(out)" = '1' ] || fail "a table that holds itself: stdout $(out | head -c 200)"
expect_err_match '--json: a table nested more than 100 deep \(does it hold itself\?\)'

# the workbench's lines from a pipe, and a study
printf '%s\n' 'corner 3' 'kinestat.corner(3).roll_deg' 'for i = 1, 2 do' 'print(i, i * i)' 'end' '{ kinestat.show("result").converged }' |
  "$KS" --json "$V" > "$T/p" 2> "$T/p.err" || fail "the workbench from a pipe: $(cat "$T/p.err")"
parse "$T/p"
[ "$(sed -n '2,$p' "$T/p" | tr '\n' ' ')" = '3.052579557825379 [true] ' ] || fail "the workbench's Lua lines: $(sed -n '2,$p' "$T/p")"
[ "$(tr '\t\n' ', ' < "$T/p.err")" = '1,1 2,4 ' ] || fail "the workbench's prints: $(cat "$T/p.err")"
printf '%s\n' 'print("study", kinestat.corner(3).converged)' 'kinestat.emit(kinestat.corner(1))' > "$T/s.lua"
expect_exit 0 "$KS" -v "$V" --json -s "$T/s.lua"
out > "$T/s"
parse "$T/s"
[ "$(err)" = "$(printf 'study\ttrue')" ] || fail "print in a study: stderr $(err)"
"$KS" -v "$V" --json -e 'corner 1' > "$T/c1"
cmp -s "$T/s" "$T/c1" || fail "kinestat.emit(kinestat.corner(1)) is not corner 1's JSON: $(head -c 200 "$T/s")"
expect_exit 0 "$KS" -v "$V" --json -e "run $T/s.lua" -e 'corner 1'
out > "$T/r"
parse "$T/r"
[ "$(wc -l < "$T/r")" = 3 ] || fail "run under --json: $(cat "$T/r")"
finish
