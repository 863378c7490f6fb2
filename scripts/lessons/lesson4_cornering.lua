-- Lesson 4: the cornering iteration.
-- Run: kinestat -s lesson4_cornering [VEHICLE]
-- analyze is one linear step from the design position.  corner repeats it:
-- the body moves, the corners close exactly, the Jacobians are updated, the
-- load the springs do not yet carry is applied again, until nothing moves.
local lesson = dofile((arg[0]:match("^(.*)/[^/]*$") or ".") .. "/_lesson.lua")
local print, pause, format = lesson.print, lesson.pause, lesson.format
local v = kinestat.load(arg[1] or "zhou2020")
print("Lesson 4 - the cornering iteration, on " .. v.name)
local lin = v:analyze(3).roll_deg
pause(format("the linear step says %.4f deg of roll at 3 m/s^2. Will the equilibrium roll more or less?", lin))
local c = v:corner(3)
for i, h in ipairs(c.history) do
  print(format("  iteration %d: roll %.6f deg, pitch %.6f deg, heave %.4f mm", i - 1, h.roll_deg, h.pitch_deg, h.heave_mm))
end
print(format("Converged after %d iterations: %.4f deg, a little more: the rolled linkage is not the design's.",
  c.iterations, c.roll_deg))
pause("the paper's Table 4 says 5.67 deg. With all four springs kinestat says 3.05. What could the paper's vehicle lack?")
local w = v:copy()
w:spring("RR", "off")
local d = w:corner(3)
print(format("Its rear-right spring: without it, roll %.3f deg and pitch %.3f deg, the paper's 5.67 and 1.69.",
  d.roll_deg, d.pitch_deg))
