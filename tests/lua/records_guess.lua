-- tests/lua/records_guess.lua - a record answers a key it does not have
-- with an error that guesses the key meant, instead of nil; a mistyped
-- method of a vehicle object likewise.  A key the record has with no value
-- (its JSON's null) or that the script set to nil still reads as nil, and
-- kinestat.has / rawget test for an optional key without the error.
-- (run as kinestat -v vehicles/zhou2020.lua -s FILE)

-- the message of the error f raises, without its "stdin:1: " place
local function raised(f)
  local ok, e = pcall(f)
  assert(not ok, "no error")
  return (tostring(e):gsub("^[^:]*:%d+: ", ""))
end

local r = kinestat.corner(3)
-- the key that is there reads as before (Table 6: 3.0526 deg at 3 m/s^2)
assert(string.format("%.4f", r.roll_deg) == "3.0526", tostring(r.roll_deg))
local function is(got, want) assert(got == want, "got: " .. got .. "\nwant: " .. want) end
is(raised(function() return r.roll end), "no field 'roll'; did you mean 'roll_deg'?")
is(raised(function() return r.rol_deg end), "no field 'rol_deg'; did you mean 'roll_deg'?")
is(raised(function() return r.converge end), "no field 'converge'; did you mean 'converged'?")
is(raised(function() return r.roll_degrees end), "no field 'roll_degrees'; did you mean 'roll_deg'?")
-- nothing near: what there is
local m = raised(function() return r.xyzzy end)
assert(m:find("^no field 'xyzzy' %(the fields: ay, ax, model, roll_deg, pitch_deg,"), m)
assert(m:find("wheel_loads", 1, true), m)
-- the objects inside the record too
is(raised(function() return r.wheels.FL.static end), "no field 'static'; did you mean 'static_N'?")
is(raised(function() return r.axles.frnt end), "no field 'frnt'; did you mean 'front'?")
local c = kinestat.show("corners")
is(raised(function() return c.corners.FL.motion_ratoi end), "no field 'motion_ratoi'; did you mean 'motion_ratio'?")

-- a key the record has with no value: nil, no error (rigid tyres: null)
local chk = kinestat.corner(3, "check")
assert(chk.axles.front.tyres_Nm_per_deg == nil, "null reads as nil")
assert(chk.axles.front.bar_twist_deg == nil, "null reads as nil")
-- a key the script set to nil, or added
r.roll_deg = nil
assert(r.roll_deg == nil, "a key set to nil")
r.mine = 1
assert(r.mine == 1)
is(raised(function() return r.mien end), "no field 'mien'; did you mean 'mine'?")
-- an optional key: kinestat.has, rawget
local g = kinestat.show("screw", "FL")
assert(kinestat.has(g, "wrenches") and not kinestat.has(g, "note"), "kinestat.has")
assert(rawget(g, "note") == nil and rawget(g, "corner") == "FL", "rawget")
assert(kinestat.has({ a = false }, "a") and not kinestat.has({}, "a"), "kinestat.has of a plain table")
-- keys that are not strings read as nil: ipairs and # over an object work
assert(r[1] == nil and #r == 0)
for _ in ipairs(r) do error("an object has no array part") end
local n = 0
for _ in pairs(kinestat.corner(3).wheels) do n = n + 1 end
assert(n == 4, "pairs over an object: " .. n)
-- a key that is no Lua name is a key of data (a point's name), not a
-- field: nil, as compare's changed["FL.N1"] of a point that did not move
assert(kinestat.show("hardpoints").hardpoints["FL.N1"] == nil)
-- a plain table and an array of the record are left alone
assert(({}).anything == nil)
assert(kinestat.corner(3).cg[4] == nil)
-- tostring and JSON of the record are unchanged
assert(tostring(kinestat.corner(3)):find("roll", 1, true))

-- a vehicle object's mistyped method
local v = kinestat.vehicle()
is(raised(function() return v:cornr(3) end), "a kinestat vehicle has no method 'cornr'; did you mean 'corner'?")
is(raised(function() return v.nmae end), "a kinestat vehicle has no method 'nmae'; did you mean 'name'?")
is(raised(function() return v.qwertyuiop end),
  "a kinestat vehicle has no method 'qwertyuiop' (it has name, file, copy and the commands)")
assert(v:corner(3).converged == true)
print("records_guess: ok")
