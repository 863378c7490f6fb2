#!/bin/sh
# tests/cli/defect18_json_digits.sh - JSON numbers carried 12 significant
# digits while save writes 17, so the JSON could not reproduce the model,
# and sweep abscissae were rounded to 12 digits (duplicate rows with wrong
# labels).  Now a JSON number is the shortest decimal that reads back as the
# same double (1401.5 stays 1401.5, 1401.5 + 2^-42 is 1401.5000000000002,
# 2000/3 is 666.6666666666666), the JSON of show hardpoints is the model
# exactly, and the 11 abscissae of sweep ay 3 3.000000000001 1e-13 are 11
# different numbers, 3 + i 1e-13, in the JSON and in the table.  An optimum
# on its box is the bound exactly, and a Lua number reaches a command as its
# shortest decimal.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect18
# a model whose N3 needs 17, 4 and 16 digits
T=$T "$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "set and save"
kinestat.set("front.N3", { 1401.5 + 2^-42, 420.1, 2000 / 3 })
kinestat.set("rear.N13", { -1031.5, 552 + 2^-43, 287.9 })
kinestat.save(os.getenv("T") .. "/odd.lua")
LUA
expect_exit 0 "$KS" -v "$T/odd.lua" --json -e 'show hardpoints'
out > "$T/hp.json"
expect_out_match '"N3":\[1401\.5000000000002,420\.1,666\.6666666666666\]'
expect_out_match '"N13":\[-1031\.5,552\.0000000000001,287\.9\]'
expect_out_match '"N1":\[1340,650,205\]'
out | grep -Eq '[0-9]\.?[0-9]{18}' && fail "a number of more than 17 digits: $(out | grep -Eo '[0-9.]{19,}' | head -n 1)"
# every number of the JSON is the model's own double
T=$T "$KS" -v "$T/odd.lua" -s /dev/stdin <<'LUA' || fail "the JSON of show hardpoints is not the model"
local json = dofile("tests/json.lua")
local j = json.decode(assert(io.open(os.getenv("T") .. "/hp.json")):read("l")).hardpoints
local m = kinestat.show("hardpoints").hardpoints
local n = 0
local function same(a, b, where)
  if type(b) == "table" then
    assert(type(a) == "table", where .. ": not a table in the JSON")
    for k, v in pairs(b) do same(a[k], v, where .. "." .. k) end
  elseif type(b) == "number" then
    assert(a == b, string.format("%s: JSON %.17g, model %.17g", where, a or 0 / 0, b)); n = n + 1
  end
end
same(j, m, "hardpoints")
assert(n >= 4 * 3 * 11, "only " .. n .. " numbers compared")
assert(m.FL.N3[1] == 1401.5 + 2^-42 and m.FR.N3[3] == 2000 / 3 and m.RR.N13[2] == -(552 + 2^-43), "the model is not what was set")
LUA
# sweep abscissae: 11 different values, each 3 + i 1e-13 to its last places
expect_exit 0 "$KS" -v "$V" --json -e 'sweep ay 3 3.000000000001 1e-13'
out > "$T/sweep.json"
T=$T "$KS" -s /dev/stdin <<'LUA' || fail "the sweep's abscissae in the JSON"
local json = dofile("tests/json.lua")
local rows = json.decode(assert(io.open(os.getenv("T") .. "/sweep.json")):read("l")).rows
assert(#rows == 11, "rows " .. #rows)
for i, r in ipairs(rows) do
  local want = 3 + (i - 1) * 1e-13
  assert(math.abs(r.ay - want) <= 4 * 2^-51 * 3, string.format("row %d: ay %.17g, want %.17g", i, r.ay, want))
  if i > 1 then assert(r.ay > rows[i - 1].ay, string.format("row %d: ay %.17g after %.17g", i, r.ay, rows[i - 1].ay)) end
end
LUA
expect_exit 0 "$KS" -v "$V" -e 'sweep ay 3 3.000000000001 1e-13'
[ "$(out | grep -E '^ +3(\.[0-9]+)? +3\.0526 ' | awk '{ print $1 }' | sort -u | wc -l)" = 11 ] ||
  fail "the table's abscissae are not 11 different labels: $(out | grep -E '^ +3(\.[0-9]+)? ' | awk '{ print $1 }' | tr '\n' ' ')"
expect_out_match '^ +3\.0000000000001 +3\.0526 '
# an optimum on its box is the bound itself, not 205.0000000000001
expect_exit 0 "$KS" -v "$V" --json -e 'opt strut front'
expect_out_match '"N1":\[1490,625\.[0-9]+,205\],"N3":\[1509\.[0-9]+,570,822\]'
# a number from Lua reaches the command as its shortest decimal (a message
# says 0.1, not 0.10000000000000001)
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "a Lua number as a word"
local ok, e = pcall(kinestat.spring, "RR", -0.1)
assert(not ok and e:find("not '-0.1';", 1, true), e)
LUA
# a usual sweep keeps its usual 4 decimals
expect_exit 0 "$KS" -v "$V" -e 'sweep ay 0 1 0.25'
expect_out_match '^ +0\.2500 +0\.2537 '
finish
