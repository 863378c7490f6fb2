-- tests/lua/api_gone.lua - a vehicle object whose __gc has run (by hand, or
-- a finaliser that kept it) raises "the vehicle object is gone" on every
-- use instead of touching the freed session; its metatable is not reachable
-- by getmetatable.  (Run as kinestat -v vehicles/zhou2020.lua -s FILE.)
local path = "vehicles/zhou2020.lua"

local function gone(what, f, ...)
  local ok, msg = pcall(f, ...)
  assert(not ok, what .. ": no error")
  assert(tostring(msg):match("the vehicle object is gone"), what .. ": " .. tostring(msg))
end
local function uses(v)
  gone("v:copy()", function() return v:copy() end)
  gone("v:corner(3)", function() return v:corner(3) end)
  gone("v.name", function() return v.name end)
  gone("v.file", function() return v.file end)
  gone("v:show", function() return v:show("corners") end)
  assert(tostring(v) == "kinestat vehicle: (gone)", tostring(v))
end

-- getmetatable gives a name, not the table with __gc
local v = kinestat.load(path)
assert(getmetatable(v) == "kinestat.vehicle", tostring(getmetatable(v)))
assert(not pcall(function() return getmetatable(v).__gc(v) end), "getmetatable(v).__gc is callable")
assert(v:corner(3).converged)

-- __gc called by hand (the debug library still reaches it); a method
-- fetched before is refused as well
local set = v.set
debug.getmetatable(v).__gc(v)
gone("a method fetched before __gc", set, v, "front.N3", 1, 2, 3)
uses(v)
debug.getmetatable(v).__gc(v)          -- twice: harmless
uses(v)

-- the same for kinestat.vehicle(): the object goes, the live model stays
local live = kinestat.vehicle()
debug.getmetatable(live).__gc(live)
uses(live)
assert(kinestat.corner(3).converged and kinestat.vehicle().name:match("Zhou"))

-- a finaliser that resurrects a collected vehicle object
local t = setmetatable({}, { __gc = function(o) leaked = o.v end })
t.v = kinestat.load(path)
t = nil
collectgarbage(); collectgarbage()
assert(leaked ~= nil, "the finaliser did not run")
uses(leaked)
leaked = nil
collectgarbage(); collectgarbage()

-- a copy outlives its original
local a = kinestat.load(path)
local b = a:copy()
debug.getmetatable(a).__gc(a)
assert(b:corner(3).converged)
print("api_gone: all checks passed")
