# A wheel with static camber (the paper's vehicle, its linkage and contact
# points, with the FL spindle 2 mm above the wheel centre, 1.1458 deg of
# camber, the RL spindle 2.5 mm below it, -1.4321 deg, and the RL wheel
# centre 4 mm ahead of the contact point): in the design position every
# command stands the wheel on the file's contact point, so geometry, travel
# at 0, analyze and show corners give one K, the paper's 22.187 and 21.210
# N/mm (the spindle moves no link), and travel goes through it without a
# jump.  (Each took the lowest point of a circle of radius W_z - P_z, which
# lies 0.06 mm above the ground and 6 mm inboard of the contact point:
# geometry and travel said 22.2407 N/mm where analyze said 22.1871.)
. tests/lib.sh
scratch geometry_camber
C=$T/cambered.lua
sed -e 's/spindle = {1360, 670, 300}/spindle = {1360, 670, 302}/' \
  -e 's/wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300}/wheel_center = {-1336, 760, 300}, spindle = {-1336, 660, 297.5}/' \
  $V > $C
grep -q 'spindle = {1360, 670, 302}' $C && grep -q 'spindle = {-1336, 660, 297.5}' $C || fail "the cambered variant of $V"
expect_exit 0 $KS -v $C --json -e 'geometry' -e 'travel FL -0.5 0.5 0.5' -e 'travel RL -0.5 0.5 0.5' -e 'analyze' \
  -e 'show corners'
out > build/tests/out/geometry_camber.jsonl
ks_lua <<'LUA' || fail "static camber: K at the design position"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/geometry_camber.jsonl") do r[#r + 1] = json.decode(l) end
local g, tf, tr, an, sc = r[1], r[2], r[3], r[4], r[5]
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol,
    string.format("%s = %s, want %.10g", what, tostring(got), want))
end
near(g.corners.FL.camber_deg, 1.1458, 5e-5, "FL camber"); near(g.corners.RL.camber_deg, -1.4321, 5e-5, "RL camber")
for c, t in pairs({ FL = tf, RL = tr }) do
  local K = an.corners[c].K
  near(K, c == "FL" and 22.187 or 21.210, 5e-4, c .. ": analyze's K, the paper's")
  near(sc.corners[c].K, K, 1e-9, c .. ": show corners' K")
  near(g.corners[c].K_N_per_mm, K, 1e-9, c .. ": geometry's K")
  near(g.corners[c].motion_ratio, an.corners[c].motion_ratio, 1e-9, c .. ": geometry's motion ratio")
  assert(t.rows[2].travel_mm == 0)
  near(t.rows[2].K_N_per_mm, K, 1e-9, c .. ": travel 0's K")
  -- no jump: half a millimetre either side, K changes by its slope (0.02 N/mm per mm)
  near(t.rows[1].K_N_per_mm, K, 0.015, c .. ": K at -0.5 mm"); near(t.rows[3].K_N_per_mm, K, 0.015, c .. ": K at +0.5 mm")
  assert((t.rows[3].K_N_per_mm - K) * (K - t.rows[1].K_N_per_mm) > 0, c .. ": K rises steadily through the design")
  -- the contact point geometry measures from is the file's
  local want = c == "FL" and { 1360, 770, 0 } or { -1340, 760, 0 }
  for j = 1, 3 do near(g.corners[c].contact_point[j], want[j], 0, c .. ": contact point " .. j) end
end
LUA
finish
