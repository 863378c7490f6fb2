-- tests/lua/opt_synth.lua - hardpoint synthesis (opt points=... targets=...)
-- on the paper's front-left corner, each optimum checked independently of
-- opt: the points it found are set on another copy of the vehicle with set,
-- the quantity read back with geometry, and central differences of set
-- positions (+-0.01 mm) show a root between them (a sign change at the rate
-- the differences give), so the optimum is a solution and not only what the
-- optimiser says.  The live model is left alone.
-- (Run as kinestat -v vehicles/zhou2020.lua -s FILE.)
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.10g", what, tostring(got), want))
end
local live_N7 = kinestat.show("hardpoints").hardpoints.FL.N7[3]
local H = 0.01 -- mm: the independent check's differences

local function bump_steer(v) return v:geometry("FL").corners.FL.bump_steer_deg_per_mm end
local function rc(v) return v:geometry("front").axles.front.roll_centre_height_mm end
-- the point rows of an opt record by name
local function moves(r)
  local m = {}
  for _, p in ipairs(r.points) do m[p.point .. "." .. p.axis] = p end
  return m
end

-- 1. zero bump steer by N7 z alone: -0.004690 deg/mm before, N7 z 335.6721 (+3.6721)
do
  local v = kinestat.load("vehicles/zhou2020.lua")
  near(bump_steer(v), -0.004690, 5e-7, "bump steer at the design position")
  local r = v:opt{points = "front.N7.z", targets = "bump_steer_FL=0"}
  local p = moves(r)["front.N7.z"]
  near(r.targets[1].before, -0.004690, 5e-7, "the record's bump steer before")
  near(p.before, 332, 1e-12, "N7 z before")
  near(p.after, 335.6721, 5e-5, "N7 z after"); near(p.move, 3.6721, 5e-5, "N7 z move")
  assert(r.met and r.targets[1].met and r.on_box == "none" and not r.applied, "met, inside the box, not applied")
  -- the gradient is exact (through the screws): no solve for it, so fewer solves than the 20 that
  -- central differences took
  assert(r.targets[1].gradient == "exact", "bump steer's gradient: " .. tostring(r.targets[1].gradient))
  assert(r.evaluations <= 10, "solves: " .. r.evaluations)
  near(r.targets[1].after, 0, 1e-9, "bump steer after (the record)")
  -- independently: set the point there and read the geometry back
  local w = kinestat.load("vehicles/zhou2020.lua")
  w:set("front.N7", { dz = p.move })
  near(bump_steer(w), 0, 1e-9, "bump steer with N7 set where opt put it")
  w:set("front.N7", { dz = H }); local up = bump_steer(w)
  w:set("front.N7", { dz = -2 * H }); local down = bump_steer(w)
  assert(up > 0 and down < 0, "a root of bump steer between N7 z -+0.01 mm")
  -- the rate of the differences is sens's (0.0013 deg/mm per mm) and puts the root at the move to 1e-6 mm
  local rate = (up - down) / (2 * H)
  near(rate, 0.00128, 5e-5, "d bump steer / d N7 z")
  near(up - rate * H, 0, 1e-9 * 1, "the root from the differences")
  -- the live model is unchanged
  assert(kinestat.show("hardpoints").hardpoints.FL.N7[3] == live_N7, "the live model moved")
end

-- 2. roll centre 100 mm (50.161 now) by N91 and N92 together in z: +18.7126
do
  local v = kinestat.load("vehicles/zhou2020.lua")
  near(rc(v), 50.161, 5e-4, "front roll centre at the design position")
  local r = v:opt{points = "front.N91+N92.z", targets = "rc_height_front=100"}
  local m = moves(r)
  near(m["front.N91.z"].move, 18.7126, 5e-5, "N91 z move"); near(m["front.N92.z"].move, 18.7126, 5e-5, "N92 z move")
  near(m["front.N91.z"].move - m["front.N92.z"].move, 0, 1e-12, "N91 and N92 move together")
  assert(r.targets[1].gradient == "exact" and r.evaluations <= 9, "roll centre: exact, solves " .. r.evaluations)
  -- the right side mirrors the left (an axle's point): FR.N91 moved by the same z
  local w = kinestat.load("vehicles/zhou2020.lua")
  local d = m["front.N91.z"].move
  w:set("front.N91", { dz = d }); w:set("front.N92", { dz = d })
  near(rc(w), 100, 1e-7, "roll centre with N91 and N92 set where opt put them")
  w:set("front.N91", { dz = H }); w:set("front.N92", { dz = H }); local up = rc(w)
  w:set("front.N91", { dz = -2 * H }); w:set("front.N92", { dz = -2 * H }); local down = rc(w)
  assert((up - 100) * (down - 100) < 0, "a root of the roll centre at 100 mm between -+0.01 mm")
end

-- 3. both at once: N7 z +15.1385, N91 and N92 z +17.5917 (two targets, two offsets: the root of both)
do
  local v = kinestat.load("vehicles/zhou2020.lua")
  local r = v:opt{points = { "front.N7.z", "front.N91+N92.z" }, targets = { "bump_steer_FL=0", "rc_height_front=100" }}
  local m = moves(r)
  near(m["front.N7.z"].move, 15.1385, 5e-5, "both: N7 z move")
  near(m["front.N91.z"].move, 17.5917, 5e-5, "both: N91 z move"); near(m["front.N92.z"].move, 17.5917, 5e-5, "both: N92 z move")
  assert(r.met, "both targets met")
  assert(r.targets[1].gradient == "exact" and r.targets[2].gradient == "exact", "both: exact gradients")
  assert(r.evaluations <= 23, "both: solves " .. r.evaluations .. " (46 by differences)")
  -- independently: both quantities at their targets with the points set, and the
  -- Jacobian of the two quantities by the two offsets (central differences) is
  -- regular there, so the root is isolated and the least squares' minimum
  local function at(d7, d9)
    local w = kinestat.load("vehicles/zhou2020.lua")
    w:set("front.N7", { dz = d7 }); w:set("front.N91", { dz = d9 }); w:set("front.N92", { dz = d9 })
    return bump_steer(w), rc(w)
  end
  local d7, d9 = m["front.N7.z"].move, m["front.N91.z"].move
  local b0, r0 = at(d7, d9)
  near(b0, 0, 1e-9, "both: bump steer with the points set"); near(r0, 100, 1e-7, "both: roll centre with the points set")
  local b7p, r7p = at(d7 + H, d9); local b7m, r7m = at(d7 - H, d9)
  local b9p, r9p = at(d7, d9 + H); local b9m, r9m = at(d7, d9 - H)
  local J = { { (b7p - b7m) / (2 * H), (b9p - b9m) / (2 * H) }, { (r7p - r7m) / (2 * H), (r9p - r9m) / (2 * H) } }
  local det = J[1][1] * J[2][2] - J[1][2] * J[2][1]
  assert(math.abs(det) > 1e-4 * math.abs(J[1][1] * J[2][2]), "both: the Jacobian is singular: " .. det)
  -- the objective (each deviation in its unit's tolerance: 0.001 deg/mm, 1 mm) is larger at every neighbour
  local function F(bs, h) return (bs / 0.001) ^ 2 + (h - 100) ^ 2 end
  local F0 = F(b0, r0)
  for _, n in ipairs({ { b7p, r7p }, { b7m, r7m }, { b9p, r9p }, { b9m, r9m } }) do
    assert(F(n[1], n[2]) > F0, "both: a neighbour of the optimum is lower")
  end
end

-- 4. a target no chosen point can move: the rear roll centre by the front tie rod's joint.  The
-- record says so, the point stays, and independently the rear roll centre is the same to the bit
-- with N7 set 10 mm up or down; beside a target it can meet, that one is met as alone
do
  local v = kinestat.load("vehicles/zhou2020.lua")
  local rrc = function(w) return w:geometry("rear").axles.rear.roll_centre_height_mm end
  local r = v:opt{points = "front.N7.z", targets = "rc_height_rear=100"}
  assert(r.independent == "rc_height_rear does not depend on front.N7.z", "independent: " .. tostring(r.independent))
  assert(r.targets[1].gradient:match("^none") and not r.targets[1].met and not r.met, "not met, no gradient")
  near(moves(r)["front.N7.z"].move, 0, 0, "N7 stays")
  near(r.targets[1].after, r.targets[1].before, 0, "the rear roll centre after")
  local w = kinestat.load("vehicles/zhou2020.lua")
  local h0 = rrc(w)
  near(r.targets[1].before, h0, 1e-9, "the rear roll centre before")
  w:set("front.N7", { dz = 10 }); near(rrc(w), h0, 0, "rear roll centre with N7 10 mm up")
  w:set("front.N7", { dz = -20 }); near(rrc(w), h0, 0, "rear roll centre with N7 10 mm down")
  local r2 = v:opt{points = "front.N7.z", targets = { "rc_height_rear=100", "bump_steer_FL=0" }}
  assert(r2.independent == "rc_height_rear does not depend on front.N7.z", "independent beside another target")
  near(moves(r2)["front.N7.z"].after, 335.6721, 5e-5, "N7 z with the independent target beside")
  assert(r2.targets[2].met and r2.starts == 1, "bump steer met in the first local run")
  assert(r2.gradients == "rc_height_rear none (no chosen point moves it); bump_steer_FL exact", r2.gradients)
end

-- 5. apply is one undoable change of the live model
do
  local r = kinestat.opt{points = "front.N7.z", targets = "bump_steer_FL=0", apply = true}
  assert(r.applied, "applied")
  near(kinestat.show("hardpoints").hardpoints.FL.N7[3], 335.6721, 5e-5, "the live FL N7 z after apply")
  near(kinestat.show("hardpoints").hardpoints.FR.N7[3], 335.6721, 5e-5, "the live FR N7 z after apply (mirrored)")
  near(kinestat.geometry("FL").corners.FL.bump_steer_deg_per_mm, 0, 1e-9, "the live bump steer after apply")
  kinestat.undo()
  assert(kinestat.show("hardpoints").hardpoints.FL.N7[3] == live_N7, "undo took the apply back")
end
print("ok")
