# The studies' quantities of braking and traction (pitch_ax, heave_ax and
# wheel_load_ax_FL ...): on the paper vehicle and the semi-trailing saloon
# (rear drive) they are exactly the brake 5 (AX = -5 m/s^2) and accel 3
# records' figures, whose wheel loads add up to the weight and carry the
# pitch moment of m AX at the CG; sens's derivatives of them are the
# central differences of two set + brake (accel) runs; the default AX is
# the last load case's, else -5 m/s^2; mc's samples, doe's variants,
# compare's baseline and live model and opt's optimum are what set + brake
# gives for the same vehicle; a bad ax= is refused, naming it.
. tests/lib.sh
scratch study_ax

ks_lua vehicles/zhou2020.lua vehicles/semi_trailing.lua <<'LUA' || fail "the AX quantities against brake and accel"
local function rel(a, b) return math.abs(a - b) / math.max(math.abs(b), 1e-300) end
local corners = { "FL", "FR", "RL", "RR" }
for _, V in ipairs(arg) do
  local v = kinestat.load(V)
  local veh, hp = v:show("vehicle"), v:show("hardpoints").hardpoints
  for _, case in ipairs({ { "brake", 5, -5 }, { "accel", 3, 3 } }) do
    local cmd, acc, ax = case[1], case[2], case[3]
    local r = v[cmd](v, acc)
    assert(r.ax == ax and r.ay == 0 and r.converged, V .. ": " .. cmd .. " " .. acc)
    local function value(q)
      local s = v:sens(q, { ax = ax, top = 1 })
      assert(s.ax == ax and not kinestat.has(s, "ay"), V .. ": sens " .. q .. " records its AX alone")
      return s.value
    end
    local function same(q, want)
      local got = value(q)
      assert(got == want, string.format("%s: %s at AX %g: sens %.17g, %s %.17g", V, q, ax, got, cmd, want))
    end
    same("pitch_ax", r.pitch_deg)
    same("heave_ax", r.heave_mm)
    for _, c in ipairs(corners) do same("wheel_load_ax_" .. c, r.wheel_loads[c]) end
    -- the record's own figures hold: the loads carry the weight, and their
    -- change the pitch moment of m AX at the CG about the contact points
    -- (the CG where the equilibrium puts it, the contact points' x at the design)
    local sum, moment = 0, 0
    for _, c in ipairs(corners) do
      sum = sum + r.wheel_loads[c]
      moment = moment + r.wheels[c].change_N * hp[c].contact[1]
    end
    assert(rel(sum, veh.mass * 9.80665) < 1e-7, string.format("%s: the loads add up to %.6f N", V, sum))
    local want = -veh.mass * ax * r.cg[3]
    assert(rel(moment, want) < 5e-3, string.format("%s %s: the loads' moment %.3f N mm, m AX h %.3f", V, cmd, moment, want))
    assert((ax < 0) == (r.wheel_loads.FL > r.wheels.FL.static_N), V .. ": braking loads the front, traction the rear")
  end
end

-- sens against set + brake (set + accel), mirrored and one-sided: the
-- ranked rows 1, 2 and 5, each axle's N3 z and the front N92 y, each moved
-- by set POINT dAXIS=+-0.5 (an axle's point on both sides, mirrored)
local v = kinestat.load(arg[1])
local function check(q, side, ax, solve)
  local s = v:sens(q, { ax = ax, side = side, top = 100 })
  assert(s.quantity == q and s.side == side and #s.rows == 84 and s.ax == ax, "the sens record of " .. q)
  local picks = { s.rows[1], s.rows[2], s.rows[5] }
  for _, r in ipairs(s.rows) do
    local point = r.point:match("%.(.+)$") .. "." .. r.axis
    if point == "N3.z" or point == "N92.y" then picks[#picks + 1] = r end
  end
  assert(#picks == 6, "six coordinates (N3 z of each axle, the front N92 y): " .. #picks)
  for _, r in ipairs(picks) do
    local function at(d)
      local c = v:copy()
      c:set(r.point, { ["d" .. r.axis] = d })
      return solve(c)
    end
    local want = at(0.5) - at(-0.5)
    assert(rel(r.derivative, want) <= 1e-6, string.format("%s %s %s: sens %.12g, set + solve %.12g", q, r.point,
      r.axis, r.derivative, want))
  end
  return s
end
local s = check("pitch_ax", "both", -5, function(c) return c:brake(5).pitch_deg end)
assert(s.unit == "deg/mm" and math.abs(s.value - 1.0730) < 5e-5, "pitch 1.0730 deg under brake 5: " .. s.value)
local h = v:sens("heave_ax", { ax = -5, top = 1 }).value
assert(math.abs(h - (-6.471)) < 5e-4, "heave -6.471 mm under brake 5: " .. h)
check("heave_ax", "left", 3, function(c) return c:accel(3).heave_mm end)
check("wheel_load_ax_RL", "left", 3, function(c) return c:accel(3).wheel_loads.RL end)
assert(v:sens("wheel_load_ax_FL", { top = 1 }).unit == "N/mm", "the unit of a wheel load's derivative")

-- the default AX: the last load case's, else -5 m/s^2; the AY quantities keep their AY
local w = kinestat.load(arg[1])
assert(w:sens("pitch_ax", { top = 1 }).ax == -5, "-5 m/s^2 without a load case")
local acc = w:accel(3)
local d = w:sens("pitch_ax", { top = 1 })
assert(d.ax == 3 and d.value == acc.pitch_deg, "the last accel's AX")
w:corner(3, { ax = -2 })
assert(w:sens("heave_ax", { top = 1 }).ax == -2, "the last corner's ax=")
w:corner(3)
assert(w:sens("pitch_ax", { top = 1 }).ax == -5, "a corner without AX: -5 m/s^2")
local both = w:mc(2, { quantities = "roll,pitch_ax", tol = 0 })
assert(both.ay == 3 and both.ax == -5 and rel(both.statistics.roll.mean, 3.0526) < 2e-5, "mc: AY 3 and AX -5")
LUA

# mc: each sample's pitch_ax and wheel load is set + brake 5 of its own deviations (keep=points: the
# rows' deviations of FL.N3 added to the design's point)
expect_exit 0 "$KS" -v "$V" -e "mc 4 points=FL.N3:1 quantities=pitch_ax,wheel_load_ax_FL,heave_ax ax=-5 keep=points rows=$T/mc.csv"
expect_out_match '^longitudinal acceleration AX +-5\.0000 +m/s\^2$'
T=$T ks_lua "$V" <<'LUA' || fail "mc's samples against set + brake"
local f = assert(io.open(os.getenv("T") .. "/mc.csv"))
local head = {}
for k in f:read("l"):gmatch("[^,]+") do head[#head + 1] = k end
assert(table.concat(head, ",") == "sample,pitch_ax_deg,wheel_load_ax_FL_N,heave_ax_mm,d_FL_N3_x_mm,d_FL_N3_y_mm,d_FL_N3_z_mm",
  "the columns: " .. table.concat(head, ","))
local v = kinestat.load(arg[1])
local n3 = v:show("hardpoints").hardpoints.FL.N3
local n = 0
for line in f:lines() do
  local x = {}
  for k in line:gmatch("[^,]+") do x[#x + 1] = tonumber(k) end
  local c = v:copy()
  c:set("FL.N3", { n3[1] + x[5], n3[2] + x[6], n3[3] + x[7] })
  local b = c:brake(5)
  -- (the deviations written to 1e-6 mm)
  assert(math.abs(x[2] - b.pitch_deg) < 1e-7 and math.abs(x[3] - b.wheel_loads.FL) < 1e-5 and
    math.abs(x[4] - b.heave_mm) < 1e-6, string.format("sample %d: %.9f %.6f %.9f, brake %.9f %.6f %.9f", x[1],
    x[2], x[3], x[4], b.pitch_deg, b.wheel_loads.FL, b.heave_mm))
  n = n + 1
end
assert(n == 4, "4 samples")
LUA

# plot mc's nominal (the design, unscattered; with a baseline, in export's rows) is at the mc's AX:
# accel 3's pitch, -0.6681415439 deg to export's 10 digits
expect_exit 0 "$KS" -v "$V" -e baseline -e 'mc 20 quantities=pitch_ax ax=3' -e "export mc pitch_ax $T/h.csv"
[ "$(sed -n 2p "$T/h.csv" | cut -d, -f3-)" = "-0.6681415439,-0.6681415439" ] ||
  fail "mc's nominal pitch_ax at AX 3: $(sed -n 1,2p "$T/h.csv" | tr '\n' ' ')"
"$KS" -v "$V" -e 'accel 3' --json | grep -q '"pitch_deg":-0\.66814154' || fail "accel 3's pitch is not -0.66814154 deg"

# doe: each variant's figures are set + accel 3's at its factor's value
ks_lua "$V" <<'LUA' || fail "doe's variants against set + accel"
local v = kinestat.load(arg[1])
local d = v:doe("front.N3.z", 690, 710, 10, { quantities = "pitch_ax,heave_ax,wheel_load_ax_RR", ax = 3, keep = "points" })
assert(d.ax == 3 and not kinestat.has(d, "ay") and #d.rows == 3, "doe's record")
local n3 = v:show("hardpoints").hardpoints.FL.N3
for _, r in ipairs(d.rows) do
  local c = v:copy()
  c:set("front.N3", { n3[1], n3[2], r.front_N3_z_mm })
  local a = c:accel(3)
  assert(r.pitch_ax_deg == a.pitch_deg and r.heave_ax_mm == a.heave_mm and r.wheel_load_ax_RR_N == a.wheel_loads.RR,
    string.format("variant %d: %.17g %.17g %.17g, accel %.17g %.17g %.17g", r.variant, r.pitch_ax_deg, r.heave_ax_mm,
    r.wheel_load_ax_RR_N, a.pitch_deg, a.heave_mm, a.wheel_loads.RR))
end
LUA

# compare: the baseline's and the live model's figures are their own accel 3's (the last load case's
# AX), and ax= sets another
expect_exit 0 "$KS" -v "$V" -e baseline -e 'set front.N3 dz=+28' -e 'accel 3' -e 'compare'
expect_out_match '^AX of the results at AX +3\.0000 +m/s\^2$'
expect_out_match '^pitch at AX \(equilibrium, \+ nose down\) +-0\.6681 +-0\.6[0-9]{3} +0\.0[0-9]{3} +deg$'
T=$T ks_lua "$V" <<'LUA' || fail "compare's AX results against brake and accel"
local v = kinestat.vehicle()
v:load(arg[1])
local base = v:copy()
kinestat.baseline()
v:set("front.N3", { dz = 28 })
local now = v:copy()
for _, case in ipairs({ { -5, "brake", 5 }, { 2.5, "accel", 2.5 } }) do
  local c = kinestat.compare({ ax = case[1] })
  local b, n = base[case[2]](base, case[3]), now[case[2]](now, case[3])
  assert(c.ax == case[1], "compare's AX")
  local function same(q, want_b, want_n)
    local r = c.results[q]
    assert(r.baseline == want_b and r.now == want_n and r.change == want_n - want_b,
      string.format("%s at AX %g: %.17g %.17g, %s %.17g %.17g", q, case[1], r.baseline, r.now, case[2], want_b, want_n))
  end
  same("pitch_ax", b.pitch_deg, n.pitch_deg)
  same("heave_ax", b.heave_mm, n.heave_mm)
  for _, k in ipairs({ "FL", "FR", "RL", "RR" }) do same("wheel_load_ax_" .. k, b.wheel_loads[k], n.wheel_loads[k]) end
end
LUA

# opt targets=pitch_ax: the optimum's pitch is brake 5's of the applied design
T=$T ks_lua "$V" <<'LUA' || fail "opt targets=pitch_ax"
local v = kinestat.load(arg[1])
local o = v:opt({ points = "front.N92.z:20", targets = "pitch_ax=1.0", ax = -5, apply = true })
local t = o.targets[1]
assert(t.quantity == "pitch_ax" and t.met and math.abs(t.after - 1.0) < 1e-3, "the target met: " .. tostring(t.after))
assert(t.after == v:brake(5).pitch_deg, "the optimum's pitch is brake 5's")
assert(o.applied and not kinestat.has(o, "apply_with"), "applied")
local p = kinestat.load(arg[1]):opt({ points = "front.N92.z:20", targets = "pitch_ax=1.0", ax = -5 })
assert(p.apply_with == "opt points=front.N92.z:20 targets=pitch_ax=1.0 ax=-5 apply", "apply_with keeps ax=: " .. p.apply_with)
LUA

# a bad ax= is refused, naming the option; an AX the equilibrium cannot reach names it
expect_refused "^kinestat: sens: ax must be from -100 to 100, not '200'; usage: sens QUANTITY \[AY\] \[ax=AX\]" -e 'sens pitch_ax ax=200'
expect_refused "^kinestat: mc: ax must be a finite number, not 'abc'; usage: mc N " -e 'mc 5 quantities=pitch_ax ax=abc'
expect_refused "^kinestat: doe: ax must be a finite number, not 'nan'; usage: doe " -e 'doe front.N3.z 690 700 10 ax=nan'
expect_refused "^kinestat: compare: ax must be a finite number, not 'inf'; usage: compare \[AY\] \[ax=AX\]" -e baseline -e 'compare ax=inf'
expect_refused "^kinestat: opt: ax must be from -100 to 100, not '-101'" -e 'opt points=front.N92.z:20 targets=pitch_ax=1 ax=-101'
expect_refused "^kinestat: sens: pitch_ax of the model as it is: the equilibrium at AX = -100 m/s\^2: iteration 1: front corner FL: cannot close" -e 'sens pitch_ax ax=-100'
# the names in the grammar: a mistyped one gets its guess
expect_refused "^kinestat: sens: .*'pitch_ac'.*pitch_ax" -e 'sens pitch_ac'
finish
