# Trailing, semi-trailing and three-link rears through the commands: the
# semi-trailing saloon (vehicles/semi_trailing.lua) in analyze, geometry,
# travel and corner (both solvers, check), its motion ratio and its camber
# and toe through +-30 mm of travel against this test's own turn of the arm
# about its pivot axis NA-NB (no screws: a rotation about a line); geometry
# and travel give null for the kingpin's figures and say "not steered";
# forces on the revolute balance the carrier (the test's own sum); Chrono's SemiTrailingArm and
# ThreeLinkIRS templates import to the same corners as the vehicle files,
# with their records of what was read and not taken.
. tests/lib.sh
scratch trailing
S=vehicles/semi_trailing.lua
D=tests/data/chrono

expect_exit 0 $KS -v $S --json -e 'analyze' -e 'geometry RL' -e 'travel RL -30 30 30' -e 'corner 3 check' \
  -e 'show hardpoints'
out > "$T/out"
T=$T ks_lua <<'LUA' || fail "the semi-trailing rear through the commands"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/out") do r[#r + 1] = json.decode(l) end
assert(#r == 5, "5 records, got " .. #r)
local an, geo, tr, c3, hp = table.unpack(r)
local function near(a, b, t, what)
  assert(type(a) == "number" and math.abs(a - b) <= t, string.format("%s = %s, want %.9g", what, tostring(a), b))
end
-- the test's own kinematics: the arm (the carrier) turned by th about NA -> NB
local c = hp.hardpoints.RL
local A, B = c.NA, c.NB
local u = { B[1] - A[1], B[2] - A[2], B[3] - A[3] }
local n = math.sqrt(u[1] ^ 2 + u[2] ^ 2 + u[3] ^ 2)
for i = 1, 3 do u[i] = u[i] / n end
local function turn(p, th)
  local r = { p[1] - A[1], p[2] - A[2], p[3] - A[3] }
  local d = u[1] * r[1] + u[2] * r[2] + u[3] * r[3]
  local x = { u[2] * r[3] - u[3] * r[2], u[3] * r[1] - u[1] * r[3], u[1] * r[2] - u[2] * r[1] }
  local co, si, o = math.cos(th), math.sin(th), {}
  for i = 1, 3 do o[i] = A[i] + r[i] * co + x[i] * si + u[i] * d * (1 - co) end
  return o
end
local function dist(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end
local function angles(th)
  local W, S = turn(c.wheel_center, th), turn(c.spindle, th)
  local a = { W[1] - S[1], W[2] - S[2], W[3] - S[3] }
  local m = math.sqrt(a[1] ^ 2 + a[2] ^ 2 + a[3] ^ 2)
  return math.deg(math.asin(-a[3] / m)), math.deg(math.atan(a[1], math.abs(a[2]))), W[3]
end
-- the angle that raises the wheel centre by dz (bisection)
local function raised(dz)
  local lo, hi = -0.5, 0.5
  local function f(th) return select(3, angles(th)) - c.wheel_center[3] - dz end
  local neg = f(lo) < 0
  for _ = 1, 200 do
    local mid = (lo + hi) / 2
    if (f(mid) < 0) == neg then lo = mid else hi = mid end
  end
  return (lo + hi) / 2
end
-- the motion ratio: the spring's compression per mm the contact point rises
local h = 1e-6
local lm, lp = dist(turn(c.N1, -h), c.N3), dist(turn(c.N1, h), c.N3)
local ratio = -(lp - lm) / (turn(c.contact, h)[3] - turn(c.contact, -h)[3])
for _, k in ipairs({ "RL", "RR" }) do
  near(an.corners[k].motion_ratio, ratio, 1e-6, k .. " motion ratio")
  near(an.corners[k].K, c.spring * ratio ^ 2, 1e-4, k .. " K")
  assert(an.corners[k].rank == 5, k .. " rank")
end
-- geometry: what exists, and null for the kingpin's figures
local g = geo.corners.RL
local gm, tm = angles(raised(-1e-3))
local gp, tp = angles(raised(1e-3))
near(g.camber_gain_deg_per_mm, (gp - gm) / 2e-3, 1e-6, "camber gain")
near(g.bump_steer_deg_per_mm, (tp - tm) / 2e-3, 1e-6, "bump steer")
near(g.motion_ratio, ratio, 1e-6, "geometry's ratio")
for _, k in ipairs({ "caster_deg", "kpi_deg", "scrub_mm", "trail_mm", "kingpin_offset_mm" }) do
  assert(g[k] == json.null, k .. " is null for a corner that is not steered")
end
assert(g.kingpin == "not steered", "kingpin: " .. tostring(g.kingpin))
assert(type(geo.axles.rear.roll_centre_height_mm) == "number", "the roll centre exists")
assert(type(g.svsa_mm) == "number" and type(geo.axles.rear.anti_braking_pct) == "number", "the side view and anti")
assert(geo.notes.virtual_kingpin:find("RL: a semi-trailing arm has no tie rod and no kingpin", 1, true),
  "note: " .. tostring(geo.notes.virtual_kingpin))
-- travel: exact closure at -30, 0, +30 mm against the arm turned
for i, dz in ipairs({ -30, 0, 30 }) do
  local row = tr.rows[i]
  local cam, toe = angles(raised(dz))
  near(row.travel_mm, dz, 0, "travel")
  near(row.camber_deg, cam, 1e-6, "camber at " .. dz)
  near(row.toe_deg, toe, 1e-6, "toe at " .. dz)
  assert(row.caster_deg == json.null and row.scrub_mm == json.null, "travel's kingpin figures are null")
end
-- the travel rows are not trivial: a semi-trailing arm gains negative camber and toe-in in bump
assert(tr.rows[3].camber_deg < -0.9 and tr.rows[3].toe_deg > 0.09, "camber and toe at +30 mm")
-- the side view: P's and W's dx/dz as the arm turns, and the anti-lift (braking at P, the rear's 0.4
-- of it) and anti-squat (traction at W, rear drive) they give, L 2570 mm and h 520 mm; both resist
-- the pitch, as a production semi-trailing arm's do
local function slope(p)
  local a, b = turn(p, -h), turn(p, h)
  return (b[1] - a[1]) / (b[3] - a[3])
end
local sP, sW = slope(c.contact), slope(c.wheel_center)
near(g.side_view_slope_P, sP, 1e-6, "side-view slope at P")
near(g.side_view_slope_W, sW, 1e-6, "side-view slope at W")
near(geo.axles.rear.anti_braking_pct, 100 * -sP * 2570 / 520 * 0.4, 1e-4, "anti-lift")
near(geo.axles.rear.anti_traction_pct, 100 * -sW * 2570 / 520, 1e-4, "anti-squat")
near(geo.axles.rear.anti_braking_pct, 98.7606, 1e-4, "anti-lift's figure")
near(geo.axles.rear.anti_traction_pct, 22.8202, 1e-4, "anti-squat's figure")
-- corner 3: converged, both solvers agree
assert(c3.converged == true, "corner 3 converged")
near(c3.difference.roll_deg, 0, 1e-6, "the solvers' roll")
near(c3.difference.heave_mm, 0, 1e-5, "the solvers' heave")
assert(c3.roll_deg > 1, "the body rolls")
LUA
# "not steered" once in the table: on the kingpin axis's row, not again in the note
expect_exit 0 $KS -v $S -e 'geometry RL'
[ "$(grep -c 'not steered' /tmp/ks_out.$$)" = 1 ] || fail "geometry RL says 'not steered' $(grep -c 'not steered' /tmp/ks_out.$$) times"
expect_out_match 'kingpin axis +not steered'

# the studies on the semi-trailing rear: opt strut rear's K before and after
# against this test's own motion ratio (the arm turned about NA-NB), the
# optimum inside the file's strut_box; save then load to the bit; set then undo
expect_exit 0 $KS -v $S --json -e 'opt strut rear' -e 'show hardpoints'
out > "$T/opt"
T=$T ks_lua <<'LUA' || fail "opt strut rear on the semi-trailing rear"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/opt")
local o, c = r[1], r[2].hardpoints.RL
local function turn(p, A, u, th)
  local rr, d = { p[1] - A[1], p[2] - A[2], p[3] - A[3] }, 0
  for j = 1, 3 do d = d + u[j] * rr[j] end
  local x = { u[2] * rr[3] - u[3] * rr[2], u[3] * rr[1] - u[1] * rr[3], u[1] * rr[2] - u[2] * rr[1] }
  local q = {}
  for j = 1, 3 do q[j] = A[j] + rr[j] * math.cos(th) + x[j] * math.sin(th) + u[j] * d * (1 - math.cos(th)) end
  return q
end
local u, n = { c.NB[1] - c.NA[1], c.NB[2] - c.NA[2], c.NB[3] - c.NA[3] }, 0
n = math.sqrt(u[1] ^ 2 + u[2] ^ 2 + u[3] ^ 2)
for j = 1, 3 do u[j] = u[j] / n end
local function len(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end
local function K(N1, N3)
  local h = 1e-6
  local Pm, Pp = turn(c.contact, c.NA, u, -h), turn(c.contact, c.NA, u, h)
  local mr = (len(turn(N1, c.NA, u, h), N3) - len(turn(N1, c.NA, u, -h), N3)) / (Pp[3] - Pm[3])
  return 50 * mr * mr
end
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.9g, want %.9g", what, a, b)) end
near(o.K_before, K(o.N1_before, o.N3_before), 1e-5, "K before")
near(o.K_after, K(o.N1, o.N3), 1e-5, "K after")
assert(o.K_after > o.K_before, "the optimum raises K")
local box = { N1 = { { -1230, -1150 }, { 520, 600 }, { 160, 200 } }, N3 = { { -1260, -1150 }, { 480, 600 }, { 440, 500 } } }
for name, b in pairs(box) do
  for j = 1, 3 do
    assert(o[name][j] >= b[j][1] - 1e-9 and o[name][j] <= b[j][2] + 1e-9, name .. " outside its box")
  end
end
LUA
expect_exit 0 $KS -v $S -e "save $T/saved.lua"
expect_exit 0 $KS -v "$T/saved.lua" -e 'set rear.NA dz=5' -e 'undo' -e "save $T/again.lua"
cmp -s "$T/saved.lua" "$T/again.lua" || fail "set rear.NA then undo does not give the saved file back to the bit"
$KS -v $S --json -e 'analyze' -e 'geometry RL' > "$T/a1" 2>&1
$KS -v "$T/saved.lua" --json -e 'analyze' -e 'geometry RL' > "$T/a2" 2>&1
cmp -s "$T/a1" "$T/a2" || fail "the saved semi-trailing file does not analyze to the bit as the original"
expect_exit 0 $KS -v $S -e 'set rear.NA dz=5' -e 'geometry RL'
expect_out_match 'kingpin axis +not steered'

# forces: the revolute's resultant on the carrier (a force through NA and a
# couple normal to the axis) and the spring's, against this test's own
# balance of the carrier summed from the points (forces and moments about O)
expect_exit 0 $KS -v $S --json -e 'forces RL fx=-800 fy=-1500 fz=3000' -e 'show hardpoints'
out > "$T/forces"
T=$T ks_lua <<'LUA' || fail "forces on the semi-trailing rear's revolute"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/forces")
local f, c = r[1], r[2].hardpoints.RL
local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end
local F, M = { 0, 0, 0 }, { 0, 0, 0 }
local function add(p, v, m)
  local mm = m or cross(p, v)
  for j = 1, 3 do F[j] = F[j] + (m and 0 or v[j]); M[j] = M[j] + mm[j] end
end
add(c.contact, { -800, -1500, 3000 })
local jn = f.joints.NA
add(c.NA, jn.force_N)
add(nil, nil, jn.moment_Nmm)
local d, l = {}, 0
for j = 1, 3 do d[j] = c.N1[j] - c.N3[j]; l = l + d[j] ^ 2 end
for j = 1, 3 do d[j] = d[j] / math.sqrt(l) * f.spring.force_N end
add(c.N1, d)
for j = 1, 3 do
  assert(math.abs(F[j]) < 1e-6, "force balance " .. j .. ": " .. F[j])
  assert(math.abs(M[j]) < 1e-3, "moment balance " .. j .. ": " .. M[j])
end
local ax, dot = {}, 0
for j = 1, 3 do ax[j] = c.NB[j] - c.NA[j] end
for j = 1, 3 do dot = dot + ax[j] * jn.moment_Nmm[j] end
assert(math.abs(dot) < 1e-6 * math.sqrt(ax[1] ^ 2 + ax[2] ^ 2 + ax[3] ^ 2) * jn.moment_magnitude_Nmm + 1e-6,
  "the couple is normal to the axis")
assert(f.spring.force_N > 1000 and jn.magnitude_N > 1000 and next(f.links) == nil, "loads carried, no links")
LUA
expect_exit 0 $KS -v $S -e 'forces RL fz=1000'
expect_out_match 'NA \(revolute NA-NB\)'
expect_out_match 'couple on the carrier'

# Chrono: SemiTrailingArm is the saloon's rear (the file's points in the
# suspension frame); ThreeLinkIRS is a three_link file of the same points
sed '/^  rear = semi_trailing_arm {/,/^  },/c\
  rear = three_link {\
    contact = {-1285, 705, 0}, spring = 55,\
    wheel_center = {-1285, 705, 290}, spindle = {-1285, 605, 290},\
    NA = {-900, 520, 300},\
    N4 = {-1300, 560, 420}, N5 = {-1300, 260, 440},\
    N6 = {-1320, 600, 160}, N7 = {-1330, 250, 180},\
    N1 = {-1290, 560, 180}, N3 = {-1300, 520, 470},\
  },' $S > "$T/three.lua"
grep -q 'three_link' "$T/three.lua" || fail "the scratch three-link vehicle was not written"
expect_exit 0 $KS -v $S --json -e 'analyze' -e "import chrono $D/SemiTrailingArm.json axle=rear" -e 'analyze' \
  -e "import chrono $D/ThreeLinkIRS.json axle=rear" -e 'analyze' -e "load $T/three.lua" -e 'analyze'
out > "$T/imp"
T=$T ks_lua <<'LUA' || fail "the Chrono templates"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/imp")
assert(#r == 7, "7 records, got " .. #r)
local an, is, ans, it, ant, _, an3 = table.unpack(r)
local function near(a, b, t, what)
  assert(type(a) == "number" and math.abs(a - b) <= t, string.format("%s = %s, want %.9g", what, tostring(a), b))
end
local s, t = is.axles.rear, it.axles.rear
assert(s.template == "SemiTrailingArm" and s.type == "semi_trailing_arm" and s.spring_on == "carrier", "semi: type")
assert(s.read:find('NA "Trailing Arm"."Location Chassis Outer", NB "Trailing Arm"."Location Chassis Inner"', 1, true)
  and s.read:find('N1 "Spring"."Location Arm"', 1, true), "semi read: " .. s.read)
near(s.rate, 50, 1e-12, "semi rate")
assert(s.approximations == "none", "semi approximations")
for _, w in ipairs({ "masses (Spindle, Trailing Arm)", "dampers (Shock)", "Trailing Arm.Location Spindle" }) do
  assert(s.not_taken:find(w, 1, true), "semi not taken: " .. w .. " in " .. s.not_taken)
end
assert(t.template == "ThreeLinkIRS" and t.type == "three_link", "three-link: type")
assert(t.read:find('NA "Trailing Arm"."Location Chassis", N4 "Upper Link"."Location Arm", N5 "Upper Link"."Location '
  .. 'Chassis", N6 "Lower Link"."Location Arm", N7 "Lower Link"."Location Chassis"', 1, true), "three read: " .. t.read)
near(t.rate, 55, 1e-12, "three rate")
for _, w in ipairs({ "universal-joint axes (Upper Link, Lower Link", "masses (Spindle, Trailing Arm, Upper Link, Lower Link)" }) do
  assert(t.not_taken:find(w, 1, true), "three not taken: " .. w .. " in " .. t.not_taken)
end
for _, k in ipairs({ "RL", "RR" }) do
  near(ans.corners[k].K, an.corners[k].K, 1e-9, k .. " K: the imported SemiTrailingArm is the saloon's rear")
  near(ans.corners[k].motion_ratio, an.corners[k].motion_ratio, 1e-12, k .. " ratio (semi)")
  near(ant.corners[k].K, an3.corners[k].K, 1e-9, k .. " K: the imported ThreeLinkIRS is the three_link file's rear")
  near(ant.corners[k].motion_ratio, an3.corners[k].motion_ratio, 1e-12, k .. " ratio (three-link)")
end
LUA
finish
