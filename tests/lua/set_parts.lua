-- tests/lua/set_parts.lua - anti-roll bars, tyre rates and bushings added
-- and taken away through a vehicle object's set, with undo (run as kinestat
-- -v vehicles/zhou2020.lua -s FILE).  The figure: the elastic vehicle's
-- front bar (vehicles/elastic_zhou2020.lua) gives analyze's front
-- bar_Nm_per_deg 1365.36126432871; taken away and given again, the same to
-- the bit.
local e = kinestat.load("vehicles/elastic_zhou2020.lua")
local function bar(v) return v:analyze().axles.front.bar_Nm_per_deg end
local b0 = bar(e)
assert(b0 == 1365.36126432871, b0)
local r = e:set("front.antiroll_bar", "none")
assert(r.changed == "set front.antiroll_bar none", r.changed)
assert(bar(e) == 0, bar(e))
e:set("front.antiroll_bar", "pivot", {1200, 560, 230}, "arm", {1380, 560, 240}, "link", {1380, 600, 400}, "rate", 20)
assert(bar(e) == b0, bar(e))
e:undo()
assert(bar(e) == 0, "undo: " .. bar(e))
e:redo()
assert(bar(e) == b0, "redo: " .. bar(e))
-- refused with the command's message, the object unchanged
local ok, msg = pcall(e.set, e, "front.antiroll_bar", "pivot", {1380, 560, 240}, "arm", {1380, 560, 240},
  "link", {1380, 600, 400}, "rate", 20)
assert(not ok and msg:match("the pivot lies on the arm's end"), msg)
assert(bar(e) == b0)
ok, msg = pcall(e.set, e, "rear.antiroll_bar", "none")
assert(not ok and msg:match("the rear has no anti%-roll bar to take away"), msg)
-- the tyre rate and the bushings: taken away (rigid, the paper's), given again
local v = kinestat.load("vehicles/zhou2020.lua")
local k0 = v:show("corners").corners.FL.K
v:set("front.tyre_rate", 200)
e:set("front.bushing", "none")
e:set("front.tyre_rate", "none")
ok, msg = pcall(v.set, v, "front.bushing", "none")
assert(not ok and msg:match("the front has no bushing to take away"), msg)
v:set("front.tyre_rate", "none")
assert(v:show("corners").corners.FL.K == k0)
ok, msg = pcall(v.set, v, "front.tyre_rate", "none")
assert(not ok and msg:match("no tyre rate to take away"), msg)
print("set_parts.lua: ok")
