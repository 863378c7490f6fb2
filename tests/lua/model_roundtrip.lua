-- tests/lua/model_roundtrip.lua - save then load gives the identical model;
-- undo after set restores it exactly; redo re-applies; a refused change
-- leaves the model as it was.  (run as kinestat -v vehicles/zhou2020.lua -s FILE)
local function same(a, b, path)
  path = path or "record"
  if type(a) ~= type(b) then return false, path .. ": " .. type(a) .. " vs " .. type(b) end
  if type(a) ~= "table" then
    if a == b then return true end
    return false, path .. ": " .. tostring(a) .. " vs " .. tostring(b)
  end
  for k, x in pairs(a) do
    local ok, why = same(x, b[k], path .. "." .. tostring(k))
    if not ok then return false, why end
  end
  for k in pairs(b) do
    if a[k] == nil then return false, path .. "." .. tostring(k) .. " only in the second" end
  end
  return true
end
-- the whole model as records: every hardpoint, spring and the corners' screws
local function model(v)
  local veh = v:show("vehicle")
  veh.file, veh.undo, veh.redo, veh.modified = nil, nil, nil, nil
  return { hp = v:show("hardpoints"), corners = v:show("corners"), vehicle = veh }
end
local function assert_same(a, b, what)
  local ok, why = same(a, b)
  assert(ok, what .. ": " .. tostring(why))
end

local live = kinestat.vehicle()
local original = model(live)

-- save, then load: identical to the last bit (%.17g), also after changes
local tmp = os.tmpname()
kinestat.set("front.N3", {1401.5, 420, 700})
kinestat.set("RL.N13", {-1031.25, 552.125, 287.9375})  -- one corner only: no mirror
kinestat.spring("RR", "off")
kinestat.spring("front", 31.5)
local changed = model(live)
kinestat.save(tmp)
local back = kinestat.load(tmp)
assert_same(changed, model(back), "save/load round trip")
-- and saving the loaded model again writes the same file
local tmp2 = os.tmpname()
back:save(tmp2)
local f1, f2 = io.open(tmp), io.open(tmp2)
assert(f1:read("a") == f2:read("a"), "a second save differs")
f1:close(); f2:close()
os.remove(tmp); os.remove(tmp2)
-- the corner result of the saved file is the same too
assert(back:corner(3).roll_deg == kinestat.corner(3).roll_deg)

-- undo after each change restores the model exactly, redo re-applies
kinestat.undo(); kinestat.undo(); kinestat.undo(); kinestat.undo()
assert_same(original, model(live), "undo of four changes")
local ok = pcall(kinestat.undo)
assert(not ok, "the vehicle given on the command line is the start: nothing before it to undo")
kinestat.redo(); kinestat.redo(); kinestat.redo(); kinestat.redo()
assert_same(changed, model(live), "redo of four changes")
for _ = 1, 4 do kinestat.undo() end

-- a single set, undone
kinestat.set("front.N3", {1401.5, 420, 700})
assert(model(live).corners.corners.FL.K ~= original.corners.corners.FL.K)
kinestat.undo()
assert_same(original, model(live), "undo after set")

-- a refused change (a zero-length strut) leaves the model as it was
local n1 = original.hp.hardpoints.FL.N1
local refused = pcall(kinestat.set, "front.N3", n1)
assert(not refused, "a zero-length strut must be refused")
assert_same(original, model(live), "a refused set")
print("model round trip: all checks passed")
