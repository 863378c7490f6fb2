-- tests/lua/api_words.lua - the words of a Lua call to a command: every word
-- is collected before anything is allocated, so a Lua error on the way (a
-- metamethod's, too many words) leaks nothing (tests/cli/repl_asan.sh runs
-- this file under LeakSanitizer) and no word is dropped silently.
-- (Run as kinestat -v vehicles/zhou2020.lua -s FILE.)
local function fails(pattern, f, ...)
  local ok, msg = pcall(f, ...)
  assert(not ok, "no error, want " .. pattern)
  assert(tostring(msg):match(pattern), "want /" .. pattern .. "/, got: " .. tostring(msg))
end
local function list(n, word)
  local t = {}
  for i = 1, n do t[i] = word or tostring(i) end
  return t
end
local function options(n)
  local t = {}
  for i = 1, n do t["k" .. i] = i end
  return t
end

-- 60 words reach the command (which refuses them itself); 61 do not
fails("^help: one word too many", kinestat.help, list(60))
fails("too many arguments", kinestat.help, list(61))
fails("too many arguments", kinestat.help, table.unpack(list(61)))
-- option tables count too: words past the limit are refused, not dropped
fails("^help: unknown option", kinestat.help, options(60))
fails("too many arguments", kinestat.help, options(61))
fails("too many arguments", kinestat.help, list(30), options(31))
fails("too many arguments", kinestat.vehicle().help, kinestat.vehicle(), options(61))

-- Lua errors while the words are gathered come through as they are
local boom = setmetatable({}, { __tostring = function() error("tostring boom") end })
fails("tostring boom", kinestat.help, { "corner", boom })   -- (a table argument is expanded)
fails("len boom", kinestat.help, setmetatable({}, { __len = function() error("len boom") end }))
fails("index boom", kinestat.help, setmetatable({}, {
  __len = function() return 2 end, __index = function() error("index boom") end }))
fails("tostring boom", kinestat.help, { key = boom })
fails("tostring boom", kinestat.help, list(20), { boom })

-- the words as the command gets them: numbers exactly, key=value options
local r = kinestat.set("front.N3", { 1401.5, 420, 700 })
assert(r.changed, "set gave no change")
assert(kinestat.show("hardpoints").hardpoints.FL.N3[3] == 700)
kinestat.set("front.N3", 1401.5, 420, 0.1 + 0.2)
assert(kinestat.show("hardpoints").hardpoints.FL.N3[3] == 0.1 + 0.2, "a float lost digits on the way")
assert(math.abs(kinestat.corner(3, { model = "linkage" }).roll_deg - kinestat.corner(3, "model=linkage").roll_deg) < 1e-12)
fails("model", kinestat.corner, 3, { model = "nonsense" })

-- after all those errors the model and the API still work
kinestat.undo(); kinestat.undo()
assert(math.abs(kinestat.corner(3).roll_deg - 3.0526) < 5e-4)
print("api_words: all checks passed")
