# A MacPherson strut front (vehicles/macpherson.lua) through every
# command a user has: analyze (ratio 0.9565, K 27.448, rank 5), corner with
# both load models and both solvers (check), opt (K from the full
# kinematics, the gradient from differences), sweeps, plots (a stand-in
# gnuplot: the strut chain drawn), export, save (round trip: the saved file
# analyses to the same bits).
. tests/lib.sh
scratch macpherson
M=vehicles/macpherson.lua
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF
#!/bin/sh
cat >> "$T/script"
echo "kinestat-terminal: dumb" >&2
echo "a text chart"
exit 0
EOF
chmod +x "$T/bin/gnuplot"

expect_exit 0 env PATH="$T/bin:$PATH" "$KSABS" -v $M --json -e 'analyze 3' -e 'corner 3 check' \
  -e 'corner 3 model=linkage check' -e 'opt strut front' -e 'opt strut both' -e 'sweep ay 0 3 1' \
  -e 'sweep front.N3 z 740 780 20 corner' -e 'plot geometry front to terminal' -e 'corner 3' -e 'plot roll to terminal' \
  -e "save $T/saved.lua" -e "load $T/saved.lua" -e 'analyze 3' -e 'corner 3 check'
out > "$T/out"
[ -s /tmp/ks_err.$$ ] && fail "messages on stderr: $(err)"
T=$T ks_lua <<'LUA' || fail "the MacPherson through the commands"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/out") do r[#r + 1] = json.decode(l) end
assert(#r == 14, "14 records, got " .. #r)
local function near(a, b, t, what) assert(type(a) == "number" and math.abs(a - b) <= t, string.format("%s = %s, want %.6g", what, tostring(a), b)) end
local an, cp, cl, of, ob, sa, sp, pg, c3, pr, sv, ld, an2, cp2 = table.unpack(r)
-- analyze: the MacPherson's figures (ratio 0.9565, K 27.448) on both front corners, the paper's rear
for _, c in ipairs({ "FL", "FR" }) do
  near(an.corners[c].motion_ratio, 0.9565, 5e-5, c .. " motion ratio")
  near(an.corners[c].K, 27.448, 5e-4, c .. " K")
  assert(an.corners[c].rank == 5, c .. " rank")
  near(an.corners[c].strut_length, 344.9638, 5e-5, c .. " strut length")
end
near(an.corners.RL.K, 21.210, 5e-4, "RL K")
-- corner: both load models converge, the exact check agrees (cornering table: 0.01 deg, 0.1 mm)
for name, c in pairs({ paper = cp, linkage = cl }) do
  assert(c.model == name and c.converged == true, name .. ": converged")
  assert(c.roll_deg > 0, name .. ": a left turn rolls the body right side down")
  assert(math.abs(c.difference.roll_deg) < 1e-6 and math.abs(c.difference.pitch_deg) < 1e-6, name .. ": solvers agree")
  assert(math.abs(c.difference.heave_mm) < 1e-5, name .. ": heave agrees")
  near(c.check.roll_deg, c.roll_deg, 1e-6, name .. ": check roll")
end
near(cp.roll_deg, 2.7259, 5e-4, "roll, model paper")
near(cl.roll_deg, 2.4779, 5e-4, "roll, model linkage")
-- a MacPherson rolls less than the paper's double wishbone (K 27.448 > 22.187: 3.0526 deg)
assert(cp.roll_deg < 3.0526, "the stiffer front rolls less")
-- opt: K from the full kinematics and its gradient from differences at the front only
assert(of.full_kinematics == true and of.K_gradient == "central differences of K", "front: full kinematics")
assert(of.K_from:find("the strut holds the carrier", 1, true), "front: K_from says why")
near(of.K_before, 27.448, 5e-4, "opt K before")
near(of.K_after, 36.6005, 5e-4, "opt K after")
assert(of.applied == false and of.apply_with == "opt strut front apply", "a proposal")
assert(ob.front.full_kinematics == true and ob.rear.full_kinematics == false, "both: front full, rear fixed S_H")
assert(ob.rear.K_gradient == "analytic (eq. 36)", "rear: the analytic gradient")
near(ob.rear.K_after, 32.866, 5e-4, "rear K after (optimisation table)")
near(ob.front.K_after, of.K_after, 1e-9, "front alone and in both")
-- sweeps: the AY sweep's row at 3 is corner 3; the top mount's at its design z is analyze's K
local last = sa.rows[#sa.rows]
near(last.ay, 3, 0, "last AY"); near(last.roll_deg, cp.roll_deg, 1e-9, "sweep ay roll at 3")
assert(#sp.rows == 3, "3 rows of front.N3 z")
near(sp.rows[2].z_mm, 760, 0, "design z"); near(sp.rows[2].K_FL_N_per_mm, 27.448, 5e-4, "sweep K at the design")
assert(sp.rows[1].K_FL_N_per_mm < sp.rows[2].K_FL_N_per_mm and sp.rows[2].K_FL_N_per_mm < sp.rows[3].K_FL_N_per_mm,
  "raising the top mount stiffens K")
near(sp.rows[2].roll_eq_deg, cp.roll_deg, 1e-6, "the sweep's equilibrium roll at the design z is corner 3's")
-- plot geometry: the strut chain N1 -> N3 and the lower arm and tie rod of both front corners, no upper arm
local seg = {}
for _, row in ipairs(pg.rows) do
  seg[row.element .. " " .. row.corner .. " " .. row.segment] = (seg[row.element .. " " .. row.corner .. " " .. row.segment] or "") .. row.point .. " "
end
local struts, links, upper = 0, 0, 0
for k, pts in pairs(seg) do
  if k:find("^struts F[LR]") then struts = struts + 1; assert(pts == "N1 N3 ", "the strut runs N1 -> N3: " .. pts) end
  if k:find("^links F[LR]") then links = links + 1 end
  if pts:find("N4 ") or pts:find("N51") then upper = upper + 1 end
end
assert(struts == 2 and links == 6 and upper == 0, string.format("front: %d struts, %d links, %d upper-arm points", struts, links, upper))
assert(pg.output == "terminal" and pr.output == "terminal", "drawn")
-- save: the saved file loads back and analyses and corners to the same bits
assert(sv.ok and ld.ok, "saved and loaded")
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  for _, k in ipairs({ "K", "motion_ratio", "strut_length" }) do
    assert(an2.corners[c][k] == an.corners[c][k], "after the round trip " .. c .. " " .. k)
  end
  for i = 1, 6 do assert(an2.corners[c].SH[i] == an.corners[c].SH[i], "after the round trip " .. c .. " S_H") end
end
assert(cp2.roll_deg == cp.roll_deg and cp2.check.roll_deg == cp.check.roll_deg, "the round trip corners the same")
LUA
grep -q "macpherson {" "$T/saved.lua" || fail "save does not write macpherson {}"
grep -q "title 'struts'" "$T/script" || fail "the geometry chart draws no strut"

# the table output names the type and the figures
expect_exit 0 "$KSABS" -v $M -e 'show hardpoints'
expect_out_match '^    type +macpherson$'
expect_exit 0 "$KSABS" -v $M -e 'analyze'
expect_out_match '^  motion ratio +0\.9565 +0\.9565 +0\.8408 +0\.8408$'
expect_out_match '^  K  wheel rate, eq\. 25 \(N/mm\) +27\.4479 +27\.4479 +21\.2105 +21\.2105$'
# set a MacPherson point by its alias, on the axle: both sides move, undo restores
expect_exit 0 "$KSABS" -v $M --json -e 'set front.top_mount 1320 600 780' -e 'show corners' -e 'undo' -e 'show corners'
sed -n 2p /tmp/ks_out.$$ | grep -q '"FL":{[^}]*"K":27\.6196' || fail "set front.top_mount: K at z 780 is not 27.6196"
sed -n 2p /tmp/ks_out.$$ | grep -q '"FR":{[^}]*"K":27\.6196' || fail "set front.top_mount: FR did not follow"
sed -n 4p /tmp/ks_out.$$ | grep -q '"FL":{[^}]*"K":27\.4478' || fail "undo: K is not back to 27.448"
# steering a MacPherson: the rack turns both wheels about their kingpins
# (N8 to the top mount); the curve is mirror-symmetric (the left wheel at
# -R is the right wheel at +R, negated), steer R moves the live model as the
# curve's row says, undo takes it back
expect_exit 0 "$KSABS" -v $M --json -e 'steer curve -10 10 10' -e 'steer 10' -e 'geometry FL' -e undo -e 'geometry FL'
ks_lua /tmp/ks_out.$$ <<'LUA' || fail "steering the MacPherson"
local json = dofile("tests/json.lua")
local r = {}
for line in io.lines(arg[1]) do r[#r + 1] = json.decode(line) end
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.10g, want %.10g", what, a, b)) end
local c = r[1].rows
near(c[2].angle_left_deg, 0, 1e-9, "rack 0: no steer angle")
near(c[1].angle_left_deg, -c[3].angle_right_deg, 1e-9, "left at -10 = - right at +10")
near(c[1].angle_right_deg, -c[3].angle_left_deg, 1e-9, "right at -10 = - left at +10")
near(c[3].angle_left_deg, -4.3835, 5e-5, "left at +10 mm")
near(c[3].ackermann_pct, 19.6156, 5e-5, "Ackermann at +10 mm")
near(r[2].angle_left_deg, c[3].angle_left_deg, 1e-9, "steer 10 = the curve's row")
assert(math.abs(r[3].corners.FL.toe_deg - 4.3835) < 5e-5, "geometry FL steered: toe " .. tostring(r[3].corners.FL.toe_deg))
near(r[5].corners.FL.toe_deg, 0, 1e-9, "undo: the wheel straight again")
LUA
finish
