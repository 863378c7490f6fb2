-- tests/rows.lua - what the command tests read back from kinestat: its
-- JSON lines and CSV files, and numbers compared within a tolerance.
-- Usage: local t = dofile("tests/rows.lua")
local json = dofile("tests/json.lua")
local M = {}
-- the records of a file of JSON lines (--json), in order
function M.lines(path)
  local r = {}
  for l in io.lines(path) do r[#r + 1] = json.decode(l) end
  return r
end
-- the rows of a CSV file kinestat wrote (each a table by the header's
-- names, numbers as numbers, quoted texts without their quotes) and its
-- header's names
function M.csv(path)
  local rows, head = {}, nil
  for l in io.lines(path) do
    local f = {}
    for v in (l .. ","):gmatch("([^,]*),") do f[#f + 1] = v end
    if not head then head = f else
      local row = {}
      for i, k in ipairs(head) do row[k] = tonumber(f[i]) or f[i]:gsub('^"(.*)"$', "%1") end
      rows[#rows + 1] = row
    end
  end
  return rows, head
end
-- a is a number within t of b (what names it in the message)
function M.near(a, b, t, what)
  assert(type(a) == "number" and math.abs(a - b) <= t, string.format("%s = %s, want %.10g", what, tostring(a), b))
end
return M
