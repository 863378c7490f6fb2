-- _lesson.lua - what the lessons share (not a lesson: each lesson loads it):
-- print, every line at most 78 columns for a class that reads them from a
-- projector, a long line broken at a word and its rest indented by two (each
-- line of a text of several lines on its own); format, string.format with
-- every %f number written by kinestat.fixed, so that a lesson never prints
-- -0.000; and pause, a question for the student to answer before the lesson
-- goes on (Enter; without a terminal it goes straight on).
local M = {}

local function wrap_line(s)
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

local function wrap(s)
  local out = {}
  for line in (s .. "\n"):gmatch("([^\n]*)\n") do
    out[#out + 1] = wrap_line(line)
  end
  return table.concat(out, "\n")
end

function M.print(s) io.write(s and wrap(s) or "", "\n") end

-- string.format(fmt, ...), but %[W].Df as kinestat.fixed(x, D) (padded to W)
function M.format(fmt, ...)
  local args, i = table.pack(...), 0
  return (fmt:gsub("%%([-+ #0]*)(%d*)(%.?%d*)([%a%%])", function(flags, width, prec, conv)
    if conv == "%" then return "%" end
    i = i + 1
    if conv ~= "f" then return string.format("%" .. flags .. width .. prec .. conv, args[i]) end
    local text = kinestat.fixed(args[i], tonumber(prec:sub(2)) or 6)
    if flags:find("+", 1, true) and text:sub(1, 1) ~= "-" then text = "+" .. text end
    return string.format("%" .. (flags:find("-", 1, true) and "-" or "") .. width .. "s", text)
  end))
end

function M.pause(question)
  M.print("")
  M.print("Predict: " .. question)
  io.write("(think, then press Enter) ")
  io.read("l")
  print()
end

return M
