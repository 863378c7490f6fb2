-- tests/lua/save_parts.lua - a study gives a vehicle written by hand an
-- anti-roll bar, tyre rates and bushings through a vehicle object's set,
-- saves it into its own file and loads it again (run as kinestat -v
-- vehicles/zhou2020.lua -s FILE).  The file gains the parts' lines and
-- nothing else, the vehicle loaded again has the figures of before the save
-- to the bit (corner 3's roll and its roll stiffness split, the bar's roll
-- stiffness), and taken away again and saved the file is the original to
-- the byte.  The figure from elsewhere: vehicles/elastic_zhou2020.lua has
-- this bar, its front bar stiffness at the wheels 1365.36126432871 N m/deg.
local function read(path)
  local f = assert(io.open(path, "rb"))
  local t = f:read("a")
  f:close()
  return t
end
local function write(path, t)
  local f = assert(io.open(path, "wb"))
  f:write(t)
  f:close()
end
local function lines(t)
  local l = {}
  for s in t:gmatch("([^\n]*)\n") do l[#l + 1] = s end
  return l
end
local function split(v)
  local c = v:corner(3)
  return { c.roll_deg, c.axles.front.bar_Nm_per_deg, c.axles.front.roll_stiffness_Nm_per_deg,
    c.axles.rear.roll_stiffness_Nm_per_deg, c.front_share_pct }
end
local function same(a, b, what)
  for k = 1, #a do assert(a[k] == b[k], what .. ": " .. tostring(b[k]) .. ", before " .. tostring(a[k])) end
end

local orig = read("vehicles/semi_trailing.lua")
local tmp = os.tmpname()
write(tmp, orig)
local v = kinestat.load(tmp)
v:set("front.antiroll_bar", "pivot", {1200, 560, 230}, "arm", {1380, 560, 240}, "link", {1380, 600, 400}, "rate", 20)
v:set("rear.tyre_rate", 160)
v:set("front.bushing", 6000)
local before = split(v)
assert(before[2] > 0, "no bar: " .. tostring(before[2]))
local r = v:save(tmp)
assert(r.parts == 3 and r.rewritten == 0, "save: parts " .. tostring(r.parts) .. ", numbers " .. tostring(r.rewritten))
-- the file: the original's lines in their order, and the parts' lines between them
local a, b, i, added = lines(orig), lines(read(tmp)), 1, {}
for _, s in ipairs(b) do
  if s == a[i] then i = i + 1 else added[#added + 1] = s end
end
assert(i == #a + 1, "an original line is missing or changed: " .. tostring(a[i]))
assert(#added == 6, "lines written in: " .. table.concat(added, " | "))
assert(added[1] == "    antiroll_bar = {" and added[5] == "    bushing = 6000," and added[6] == "    tyre_rate = 160,",
  table.concat(added, " | "))
-- loaded again: the same figures to the bit
local w = kinestat.load(tmp)
same(before, split(w), "loaded again")
-- taken away again: the original to the byte
w:set("front.antiroll_bar", "none")
w:set("rear.tyre_rate", "none")
w:set("front.bushing", "none")
w:save(tmp)
assert(read(tmp) == orig, "taken away: the file is not the original")
-- set, undone, saved: nothing written in
w:set("rear.tyre_rate", 160)
w:undo()
r = w:save(tmp)
assert(r.parts == 0 and read(tmp) == orig, "undone: the file changed")

-- one corner set apart from its axle (a rear tyre of 170 N/mm on RL alone):
-- the rear's table takes the tyre rate, RR (as it was) a table of its own
-- after it; loaded again, the tyres and corner 3 as before; undone and
-- saved, the original to the byte
write(tmp, orig)
v = kinestat.load(tmp)
v:set("RL.tyre_rate", 170)
before = split(v)
local tyres = v:analyze().tyres
assert(tyres == "FL rigid, FR rigid, RL 170, RR rigid N/mm", "tyres: " .. tostring(tyres))
r = v:save(tmp)
assert(r.parts == 2 and r.rewritten == 0, "RL: parts " .. tostring(r.parts) .. ", numbers " .. tostring(r.rewritten))
a, b, i, added = lines(orig), lines(read(tmp)), 1, {}
for _, s in ipairs(b) do
  if s == a[i] then i = i + 1 else added[#added + 1] = s end
end
assert(i == #a + 1, "RL: an original line is missing or changed: " .. tostring(a[i]))
local rr = table.concat(added, "\n")
assert(added[1] == "    tyre_rate = 170," and rr:find("\n  RR = semi_trailing_arm {\n", 1, true) and
  not rr:find("tyre_rate", 22, true), "RL: " .. rr)
w = kinestat.load(tmp)
same(before, split(w), "RL, loaded again")
assert(w:analyze().tyres == tyres, "RL, loaded again: " .. tostring(w:analyze().tyres))
v:undo()
v:save(tmp)
assert(read(tmp) == orig, "RL undone: the file is not the original")
os.remove(tmp)

-- the bar the elastic file has, given to the paper's vehicle: that file's figure
local e = kinestat.load("vehicles/elastic_zhou2020.lua")
local p = kinestat.load("vehicles/zhou2020.lua")
p:set("front.antiroll_bar", "pivot", {1200, 560, 230}, "arm", {1380, 560, 240}, "link", {1380, 600, 400}, "rate", 20)
assert(p:analyze().axles.front.bar_Nm_per_deg == e:analyze().axles.front.bar_Nm_per_deg)
assert(e:analyze().axles.front.bar_Nm_per_deg == 1365.36126432871)
print("save_parts.lua: ok")
