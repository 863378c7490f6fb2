-- Lesson 5: the optimisation.
-- Run: kinestat -s lesson5_optimisation [VEHICLE]
-- K = ks ((r_s.S_H)/(r_H.S_H))^2 (eq. 36): moving the strut's mounts turns
-- r_s and nothing else, so the stiffest spring is where the strut lines up
-- best with the motion S_H, inside the box the body and wheel leave free.
local lesson = dofile((arg[0]:match("^(.*)/[^/]*$") or ".") .. "/_lesson.lua")
local print, pause, format = lesson.print, lesson.pause, lesson.format
local v = kinestat.load(arg[1] or "zhou2020")
print("Lesson 5 - the optimisation, on " .. v.name)
local o = v:opt("strut", "front")
print(format("Front: K %.4f -> %.4f N/mm (+%.2f %%), N3 moved to (%.2f, %.2f, %.2f) mm.",
  o.K_before, o.K_after, o.gain_pct, o.N3[1], o.N3[2], o.N3[3]))
print(format("Its motion ratio went from %.4f to %.4f.", o.motion_ratio_before, o.motion_ratio_after))
local before = v:corner(3).roll_deg
pause(format("with both axles' optima applied, how much of the %.3f deg of roll is left?", before))
local w = v:copy()
w:opt("strut", "both", "apply")
local after = w:corner(3).roll_deg
print(format("%.3f deg: %.1f %% less, a third - the roll follows the virtual springs' K.", after,
  100 * (1 - after / before)))
