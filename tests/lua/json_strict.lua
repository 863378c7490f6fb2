-- tests/lua/json_strict.lua - the tests' JSON reader (tests/json.lua) is strict: it takes
-- RFC 8259 numbers, strings and escapes and refuses the forms that are not
-- JSON (1., 01, .5, +1, a bad \u escape), so that a test that reads
-- kinestat's JSON back catches output that is not.
local json = dofile("tests/json.lua")
for _, good in ipairs{ "0", "-0", "1.5", "-12e3", "1E+2", "0.25e-1", '"a\\u0041"', "[1,2]", '{"a":null}' } do
  assert(pcall(json.decode, good), good) end
for _, bad in ipairs{ "1.", "01", "-", ".5", "1e", "+1", "00", '"\\u00G1"', "1.e3" } do
  assert(not pcall(json.decode, bad), bad) end

