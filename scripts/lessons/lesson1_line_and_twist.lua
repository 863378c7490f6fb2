-- Lesson 1: a line and a twist.
-- Run: kinestat -s lesson1_line_and_twist [VEHICLE]   (Enter goes on; without a terminal it runs through)
-- A force along a line is the wrench [s; r x s]; a small rigid motion is the
-- twist [v; w]; their reciprocal product f.v + m.w is the power of the force
-- in the motion.  A link can only push along its line: the motion it allows
-- is one in which that power is zero.
local lesson = dofile((arg[0]:match("^(.*)/[^/]*$") or ".") .. "/_lesson.lua")
local print, pause, format = lesson.print, lesson.pause, lesson.format
local v = kinestat.load(arg[1] or "zhou2020")
local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end
local function dot6(a, b) local s = 0 for i = 1, 6 do s = s + a[i] * b[i] end return s end
local function line(a, b) -- the unit line from a to b, [s; a x s]
  local d = { b[1] - a[1], b[2] - a[2], b[3] - a[3] }
  local n = math.sqrt(d[1] ^ 2 + d[2] ^ 2 + d[3] ^ 2)
  local s = { d[1] / n, d[2] / n, d[3] / n }
  local m = cross(a, s)
  return { s[1], s[2], s[3], m[1], m[2], m[3] }
end
local function zero(x) return math.abs(x) < 1e-9 and "0 (below 1e-9)" or format("%.4g", x) end

print("Lesson 1 - a line and a twist, on " .. v.name)
local hp = v:show("hardpoints").hardpoints.FL
local tie = line(hp.N6, hp.N7)
print(format("The front-left tie rod runs from N6 (%.1f, %.1f, %.1f) to N7 (%.1f, %.1f, %.1f) mm.",
  hp.N6[1], hp.N6[2], hp.N6[3], hp.N7[1], hp.N7[2], hp.N7[3]))
print(format("As a unit line [s; r x s]: s = (%.4f, %.4f, %.4f), r x s = (%.1f, %.1f, %.1f) mm.",
  tie[1], tie[2], tie[3], tie[4], tie[5], tie[6]))
local SH = v:show("corners").corners.FL.SH
print(format("The wheel's instantaneous screw S_H = [v; w] = (%.2f, %.2f, %.2f; %.4f, %.4f, %.4f).",
  SH[1], SH[2], SH[3], SH[4], SH[5], SH[6]))
pause("what is the reciprocal product of the tie rod's line with S_H?")
print("It is " .. zero(dot6(tie, SH)) .. ". The tie rod does no work in the motion S_H - that is what S_H is.")

pause("move the tie rod's inner joint N7 10 mm up. Is the old S_H still reciprocal to the moved tie rod?")
local w = v:copy()
w:set("FL.N7", { dz = 10 })
local hp2 = w:show("hardpoints").hardpoints.FL
local moved = line(hp2.N6, hp2.N7)
print(format("No: the moved line's product with the old S_H is %.2f mm/rad.", dot6(moved, SH)))
local SH2 = w:show("corners").corners.FL.SH
print(format("The new S_H = (%.2f, %.2f, %.2f; %.4f, %.4f, %.4f) is reciprocal again: %s.",
  SH2[1], SH2[2], SH2[3], SH2[4], SH2[5], SH2[6], zero(dot6(moved, SH2))))
print("Every link's line is reciprocal to S_H; move a link and S_H turns to stay so (show screw FL lists all five).")
