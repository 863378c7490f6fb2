-- Lesson 2: one corner's screw.
-- Run: kinestat -s lesson2_corner_screw [VEHICLE]
-- S_H is a screw: a turn about an axis and a slide along it.  Its pitch says
-- how far per radian; its axis may lie far from the wheel.  plot screw draws
-- it with the five constraint lines it is reciprocal to.  The strut adds no
-- constraint, so its mounts change K but never S_H.
local lesson = dofile((arg[0]:match("^(.*)/[^/]*$") or ".") .. "/_lesson.lua")
local print, pause, format = lesson.print, lesson.pause, lesson.format
local v = kinestat.load(arg[1] or "zhou2020")
print("Lesson 2 - one corner's screw, on " .. v.name)
local s = v:show("screw", "FL")
print(format("Front-left: S_H turns about an axis along (%.4f, %.4f, %.4f) and slides %.2f mm per radian along it.",
  s.SH.direction[1], s.SH.direction[2], s.SH.direction[3], s.SH.pitch))
print(format("Its axis passes %.0f mm from the contact point P.", s.SH.distance_P))
print(format("Per radian the wheel rises %.1f mm at P and the strut travels %.1f mm: motion ratio %.4f,",
  s.ratio.rH_SH, s.ratio.rs_SH, s.ratio.motion_ratio))
print(format("so the %.0f N/mm spring feels like K = %.4f N/mm at the wheel.", s.ratio.ks, s.ratio.K))
print("")
print("plot screw FL draws it, here seen from the front: the five links' lines s1-s5, the joints, P, and S_H with its pitch.")
local ok, chart = pcall(v.plot, v, "screw", "FL", "view=front", "to", "terminal", "size", "78x40")
if ok then
  io.write((chart.text:gsub("^\n", ""):gsub(" +\n", "\n"):gsub("\n\n+$", "\n")))
  if rawget(chart, "axis_drawn") == false then
    print(format("S_H runs %.0f mm from P, outside the corner: the arrow from P points at it, and the dashed line beside the arrow's tip is parallel to it.", chart.distance_P))
  end
else
  print("(no chart here: " .. tostring(chart) .. ")")
end
pause("each line s_k is a force a link can carry. Why can none of them stop the wheel turning about S_H?")
local most = 0
for k = 1, 5 do most = math.max(most, math.abs(s.wrenches[tostring(k)].reciprocal)) end
print(format("s_k . S_H is the power of a unit force along s_k on the motion S_H, and it is 0 for all five (at most %.4f mm here: show screw's last row). No link's force does work on that motion, so none resists it: S_H is the one motion all five lines allow.", most))
pause("raise the strut's top mount N3 by 28 mm. Does S_H change? Does K?")
local w = v:copy()
w:set("front.N3", { dz = 28 })
local t = w:show("screw", "FL")
print(format("S_H's pitch %.2f mm/rad (was %.2f): unchanged, the strut is no link.", t.SH.pitch, s.SH.pitch))
print(format("K %.4f N/mm (was %.4f): the strut line turned, its share of the motion grew (ratio %.4f).",
  t.ratio.K, s.ratio.K, t.ratio.motion_ratio))
pause("and the rear-left multi-link: is its pitch positive or negative?")
local r = v:show("screw", "RL")
print(format("%.1f mm/rad: a left-handed screw (it slides backwards as it turns).", r.SH.pitch))
