-- tests/lua/geometry_study.lua - a wheel-geometry study through the Lua API: the
-- front upper ball joint N4 swept in height on a vehicle object, its camber
-- gain and roll-centre height read from kinestat's geometry and checked
-- against the slope of its travel rows; the live model untouched.
-- (Run as kinestat -v vehicles/zhou2020.lua -s FILE.)
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
local live = kinestat.geometry()
local v = kinestat.load("vehicles/zhou2020.lua")
local gain, rc = {}, {}
for z = 667, 707, 10 do
  v:set("front.N4", { 1330, 664.5, z })
  local g = v:geometry("front")
  local fl = g.corners.FL
  gain[z], rc[z] = fl.camber_gain_deg_per_mm, g.axles.front.roll_centre_height_mm
  -- the rate from S_H is the slope of the exact travel, at every height of N4
  local t = v:travel("FL", -0.5, 0.5, 1).rows
  near(fl.camber_gain_deg_per_mm, t[2].camber_deg - t[1].camber_deg, 1e-4, "camber gain at N4 z " .. z)
  near(g.axles.front.roll_centre_height_mm, (t[1].roll_centre_height_mm + t[2].roll_centre_height_mm) / 2, 1e-3,
    "roll centre at N4 z " .. z)
end
-- the design height gives wheel geometry's roll centre and the live model's figures
near(rc[687], 50.16, 5e-3, "roll centre at the design N4 (50.16 mm)")
near(gain[687], live.corners.FL.camber_gain_deg_per_mm, 1e-12, "camber gain at the design N4")
-- a higher upper ball joint: more negative camber gain, a higher roll centre (the figures of this sweep)
near(gain[667], -0.0016090, 1e-7, "camber gain, N4 z 667"); near(rc[667], 23.3882, 1e-4, "roll centre, N4 z 667")
near(gain[707], -0.0203284, 1e-7, "camber gain, N4 z 707"); near(rc[707], 73.8768, 1e-4, "roll centre, N4 z 707")
for z = 677, 707, 10 do
  assert(gain[z] < gain[z - 10] and rc[z] > rc[z - 10], "monotonic in N4's height at " .. z)
end
-- the live model is untouched, and travel on it is the same function
near(kinestat.geometry().axles.front.roll_centre_height_mm, 50.16, 5e-3, "live roll centre")
local rows = kinestat.travel("front", -10, 10, 10, { mode = "roll" }).rows
assert(#rows == 3 and rows[1].other_travel_mm == 10 and kinestat.show("vehicle").undo == 0)
print("geometry_study: all checks passed")
