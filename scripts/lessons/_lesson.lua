-- _lesson.lua - what the lessons share (not a lesson: each lesson loads it):
-- print, every line at most 78 columns for a class that reads them from a
-- projector, a long line broken at a word and its rest indented by two; and
-- pause, a question for the student to answer before the lesson goes on
-- (Enter; without a terminal it goes straight on).
local M = {}

local function wrap(s)
  local lead = s:match("^%s*")
  local out, line = {}, lead
  for word in s:gmatch("%S+") do
    if #line > #lead and #line + 1 + #word > 78 then
      out[#out + 1] = line
      line = lead .. "  " .. word
    else
      line = line .. (#line > #lead and " " or "") .. word
    end
  end
  out[#out + 1] = line
  return table.concat(out, "\n")
end

function M.print(s) io.write(s and wrap(s) or "", "\n") end

function M.pause(question)
  M.print("\nPredict: " .. question)
  io.write("(think, then press Enter) ")
  io.read("l")
  print()
end

return M
