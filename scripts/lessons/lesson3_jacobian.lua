-- Lesson 3: the full-vehicle Jacobian.
-- Run: kinestat -s lesson3_jacobian [VEHICLE]
-- The body sits on four virtual springs K along the vertical lines r_H at
-- the contact points.  Only heave, roll and pitch move it; three springs
-- are independent, the fourth follows (n).  The cornering load is a pure
-- roll moment; the springs' forces and travels give the roll.
local lesson = dofile((arg[0]:match("^(.*)/[^/]*$") or ".") .. "/_lesson.lua")
local print, pause, format = lesson.print, lesson.pause, lesson.format
local v = kinestat.load(arg[1] or "zhou2020")
print("Lesson 3 - the full-vehicle Jacobian, on " .. v.name)
local a = v:analyze(3)
print(format("At AY = 3 m/s^2 the load is a roll moment of %.0f N mm (eq. 12).", a.wrench[4]))
print(format("r_H4 = %.4f r_H1 + %.4f r_H2 + %.4f r_H3 (eq. 27).", a.n[1], a.n[2], a.n[3]))
print(format("The springs' forces lambda = (%.2f, %.2f, %.2f) N (eq. 31).", a.lambda[1], a.lambda[2], a.lambda[3]))
print(format("Their travel dl = (%.2f, %.2f, %.2f) mm (eq. 33): the body rolls %.4f deg (eq. 35).",
  a.dl[1], a.dl[2], a.dl[3], a.roll_deg))
pause("stiffen the front springs from 30 to 40 N/mm. More roll, or less? By how much, roughly?")
local w = v:copy()
w:spring("front", 40)
local b = w:analyze(3)
print(format("Less: %.4f deg (%.1f %% less). K FL is now %.4f N/mm.", b.roll_deg,
  100 * (1 - b.roll_deg / a.roll_deg), b.corners.FL.K))
pause("switch the rear-right spring off instead. Can the body still stand?")
local x = v:copy()
x:spring("RR", "off")
local c = x:analyze(3)
print(format("Yes, on three springs: roll %.4f deg and pitch %.4f deg - it pitches now.", c.roll_deg, c.pitch_deg))
