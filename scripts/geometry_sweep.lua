-- scripts/geometry_sweep.lua - a study of wheel geometry: the front upper
-- ball joint N4 raised step by step on a vehicle object (the live model is
-- left alone), with the camber gain, the kingpin inclination and the front
-- roll centre that geometry gives at each height, and the camber at 40 mm of
-- bump that travel gives (exact closure).
-- Run: kinestat -v vehicles/zhou2020.lua -s scripts/geometry_sweep.lua [FROM TO STEP]
local from, to, step = tonumber(arg[1]) or 667, tonumber(arg[2]) or 707, tonumber(arg[3]) or 10
local v = kinestat.load("vehicles/zhou2020.lua")
local n4 = v:show("hardpoints").hardpoints.FL.N4
print("N4 z mm  camber gain deg/mm  KPI deg  roll centre mm  camber at +40 mm deg")
for z = from, to, step do
  v:set("front.N4", { n4[1], n4[2], z })
  local g = v:geometry("front")
  local bump = v:travel("FL", 40, 40, 1).rows[1]
  print(string.format("%7g  %18.5f  %7.3f  %14.2f  %20.3f", z, g.corners.FL.camber_gain_deg_per_mm,
    g.corners.FL.kpi_deg, g.axles.front.roll_centre_height_mm, bump.camber_deg))
end
