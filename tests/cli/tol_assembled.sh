# Tolerances at the assembled position: set keep=parts moves a body mount
# with the parts kept and reassembles the corner at the design wheel-centre
# height (paper FL: N7 +1 mm y: static toe +0.4402, camber -0.0263 deg; N7
# +1 mm z: toe +0.0057; N92 +1 mm y: toe -0.3065, camber -0.1073, caster
# 3.3473, KPI 8.5914), undo takes it back, a carrier point is refused;
# mc and doe build each sample from its parts by default (keep=parts):
# static toe and camber scatter, a sample's toe is set keep=parts' with the
# sample's deviations, a doe variant is set keep=parts' at its value;
# keep=points is the old model (no static toe spread); shards give the
# whole run's rows (GNU parallel's: tests/cli/tol_parallel.sh); mc summary reads the link dimensions'
# columns; the MacPherson strut and the semi-trailing arm are assembled
# (the arm's pivots on the arm scatter too), and so are a corner whose
# spring acts through a rocker (the rocker turned to close its pushrod) and
# one whose spring sits on a link (the link keeps its shape).
. tests/lib.sh
scratch tol_assembled
D=$T
G='geometry FL'
expect_exit 0 $KS -v $V --json -e "$G" -e 'set FL.N7 dy=1 keep=parts' -e "$G" -e 'undo' -e "$G" \
  -e 'set FL.N7 dz=1 keep=parts' -e "$G" -e 'undo' -e 'set FL.N92 dy=1 keep=parts' -e "$G" -e 'show hardpoints' \
  -e 'undo' -e 'set FL.N7 dy=1' -e "$G"
out > $D/set.jsonl
D=$D ks_lua <<'LUA' || fail "set keep=parts: the paper's figures, undo, the design moved alone"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("D") .. "/set.jsonl")
local g0, y, back, z, n92, hp, pts = r[1].corners.FL, r[3].corners.FL, r[5].corners.FL, r[7].corners.FL,
  r[10].corners.FL, r[11].hardpoints.FL, r[14].corners.FL
local function near(a, b, tol, what) assert(math.abs(a - b) <= tol, string.format("%s: %.6f, want %.6f", what, a, b)) end
assert(r[2].changed:match("keep=parts"), "the change says keep=parts: " .. tostring(r[2].changed))
near(y.toe_deg - g0.toe_deg, 0.4402, 5e-5, "N7 +1 y: toe")
near(y.camber_deg - g0.camber_deg, -0.0263, 5e-5, "N7 +1 y: camber")
near(back.toe_deg, g0.toe_deg, 0, "undo: toe")
near(z.toe_deg - g0.toe_deg, 0.0057, 5e-5, "N7 +1 z: toe")
near(n92.toe_deg - g0.toe_deg, -0.3065, 5e-5, "N92 +1 y: toe")
near(n92.camber_deg - g0.camber_deg, -0.1073, 5e-5, "N92 +1 y: camber")
near(n92.caster_deg, 3.3473, 5e-5, "N92 +1 y: caster")
near(n92.kpi_deg, 8.5914, 5e-5, "N92 +1 y: KPI")
-- the carrier moved: W kept its height, moved in x and y
near(hp.wheel_center[3], 300, 1e-9, "W's height")
assert(math.abs(hp.wheel_center[2] - 770) > 1e-3, "W moved sideways")
-- the design moved alone (keep=points, the default): static toe stays
near(pts.toe_deg, g0.toe_deg, 1e-12, "set without keep=parts: toe")
LUA
expect_exit 0 $KS -v $V -e 'show hardpoints'
out > $D/hp0
expect_exit 1 $KS -v $V -e 'set FL.N4 dx=1 keep=parts' -e 'show hardpoints'
expect_err_match "set FL.N4: FL.N4 is a point of the wheel carrier, not a mount on the body"
expect_exit 1 $KS -v $V -e 'set FL.N7 0 0 300 keep=parts'
expect_err_match "set FL.N7: cannot assemble: the chain N[0-9]+-N[0-9]+ cannot reach with these parts"
expect_refused "set front.tyre_rate: keep= is for a hardpoint, not a rate" -e 'set front.tyre_rate 200 keep=parts'
expect_refused "set: unknown keep 'both' \(accepted: parts, points\)" -e 'set FL.N7 dy=1 keep=both'

# from Lua: set's and mc's keep as options
ks_lua <<'LUA' || fail "Lua: v:set(..., { keep = 'parts' }), v:mc(N, { keep = 'points' })"
local v = kinestat.load("vehicles/zhou2020.lua")
local p = v:show("hardpoints").hardpoints.FL.N7
v:set("FL.N7", { p[1], p[2] + 1, p[3] }, { keep = "parts" })
assert(math.abs(v:geometry("FL").corners.FL.toe_deg - 0.4402) < 5e-5, "toe +0.4402 from Lua")
local m = v:mc(20, { quantities = "toe_FL", keep = "points" })
assert(m.keep == "points" and m.statistics.toe_FL.sd == 0, "keep=points from Lua")
LUA

# mc: toe and camber scatter with the parts (the default), not with the points
Q='quantities=toe_FL,camber_FL,caster_FL,kpi_FL,rc_height_front'
expect_exit 0 $KS -v $V --json -e "mc 200 tol=1 seed=5 $Q rows=$D/mc.csv" -e "mc summary $D/mc.csv" \
  -e "mc 50 tol=1 $Q keep=points" -e "mc 30 seed=2 points=FL.N7:1 quantities=toe_FL,camber_FL rows=$D/n7.csv"
out > $D/mc.jsonl
D=$D ks_lua <<'LUA' || fail "mc keep=parts: the assembled scatter, mc summary, keep=points"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("D") .. "/mc.jsonl")
local mc, sum, old = r[1], r[2], r[3]
assert(mc.keep == "parts" and old.keep == "points", "the record says what was kept")
assert(mc.coordinates == 176, "176 coordinates: " .. mc.coordinates)
for _, q in ipairs({ "toe_FL", "camber_FL", "caster_FL", "kpi_FL", "rc_height_front" }) do
  assert(mc.statistics[q].sd > 0.01, q .. " scatters with the parts: " .. mc.statistics[q].sd)
  for k, v in pairs(mc.statistics[q]) do assert(sum.statistics[q][k] == v, "mc summary: " .. q .. " " .. k) end
end
assert(old.statistics.toe_FL.sd == 0 and old.statistics.camber_FL.sd == 0, "keep=points: no static toe or camber spread")
-- the tie rod's dimensions move toe most: a link's length among the contributors
local lengths = 0
for _, c in ipairs(mc.contributions.toe_FL) do if c.axis == "length" then lengths = lengths + 1 end end
assert(lengths > 0, "a link dimension among toe's contributors")
local seen = false
for _, c in ipairs(sum.contributions.toe_FL) do
  if c.axis == "length" and c.point == "FL.N6-N7" then seen = true end
end
assert(seen, "mc summary names the tie rod's length FL.N6-N7")
LUA
head -n 1 $D/mc.csv | grep -q ',d_FL_N6-N7_l_mm,' || fail "the tie rod's length column: $(head -c 300 $D/mc.csv)"

# a sample is set keep=parts with its deviations: three samples of N7 alone
set -- -v $V --json
for i in 1 2 3; do
  row=$(sed -n "$((i + 1))p" $D/n7.csv)
  dx=$(echo "$row" | cut -d, -f4); dy=$(echo "$row" | cut -d, -f5); dz=$(echo "$row" | cut -d, -f6)
  set -- "$@" -e "set FL.N7 dx=$dx dy=$dy dz=$dz keep=parts" -e "$G" -e 'undo'
done
head -n 1 $D/n7.csv | grep -q '^sample,toe_FL_deg,camber_FL_deg,d_FL_N7_x_mm,d_FL_N7_y_mm,d_FL_N7_z_mm$' \
  || fail "the rows of points=FL.N7: $(head -n 1 $D/n7.csv)"
expect_exit 0 $KS "$@"
out > $D/n7set.jsonl
D=$D ks_lua <<'LUA' || fail "mc samples against set keep=parts"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("D") .. "/n7set.jsonl")
local rows = t.csv(os.getenv("D") .. "/n7.csv")
for i = 1, 3 do
  local g = r[3 * i - 1].corners.FL
  assert(math.abs(rows[i].toe_FL_deg - g.toe_deg) < 1e-5 and math.abs(rows[i].camber_FL_deg - g.camber_deg) < 1e-5,
    string.format("sample %d: toe %.6f, set keep=parts %.6f", i, rows[i].toe_FL_deg, g.toe_deg))
  assert(math.abs(g.toe_deg) > 1e-4, "sample " .. i .. " moves toe")
end
LUA

# doe: keep=parts (the default) as set keep=parts at each variant (N7, then
# N92: the parts stay those of the design, so the order does not matter)
expect_exit 0 $KS -v $V --json -e 'doe FL.N7.y 369 371 1 FL.N92.y 353.5 355.5 2 quantities=toe_FL,camber_FL' \
  -e 'doe FL.N7.y 369 371 1 quantities=toe_FL keep=points'
out > $D/doe.jsonl
set -- -v $V --json
for y7 in 369 370 371; do for y92 in 353.5 355.5; do
  set -- "$@" -e "set FL.N7 1185 $y7 332 keep=parts" -e "set FL.N92 1334 $y92 212 keep=parts" -e "$G" -e 'undo' -e 'undo'
done; done
expect_exit 0 $KS "$@"
out > $D/doeset.jsonl
D=$D ks_lua <<'LUA' || fail "doe keep=parts against set keep=parts"
local t = dofile("tests/rows.lua")
local r, s = t.lines(os.getenv("D") .. "/doe.jsonl"), t.lines(os.getenv("D") .. "/doeset.jsonl")
local d, p = r[1], r[2]
assert(d.keep == "parts" and #d.rows == 6 and d.failed == 0, "6 variants assembled")
for i, row in ipairs(d.rows) do
  local g = s[5 * i - 2].corners.FL
  assert(math.abs(row.toe_FL_deg - g.toe_deg) < 1e-9 and math.abs(row.camber_FL_deg - g.camber_deg) < 1e-9,
    string.format("variant %d: toe %.9f, set keep=parts %.9f", i, row.toe_FL_deg, g.toe_deg))
end
assert(math.abs(d.rows[5].toe_FL_deg - 0.4402) < 5e-5, "N7 371, N92 design: toe +0.4402")
for _, row in ipairs(p.rows) do assert(row.toe_FL_deg == 0, "keep=points: toe stays 0") end
LUA

# shards: --shard K/N merged give the whole run's rows, an mc's and a doe's
MC="mc 40 tol=1 seed=9 $Q"
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv"
expect_exit 0 $KS -v $V --shard 1/2 -e "$MC rows=$D/s1.csv"
expect_exit 0 $KS -v $V --shard 2/2 -e "$MC rows=$D/s2.csv"
{ cat $D/s1.csv; tail -n +2 $D/s2.csv; } | cmp -s - $D/whole.csv || fail "2 shards of mc keep=parts differ from the whole run"
W='doe FL.N7.y 368 372 1 FL.N92.x 1333 1335 1 quantities=toe_FL,camber_FL'
expect_exit 0 $KS -v $V -e "$W rows=$D/doe.csv"
expect_exit 0 $KS -v $V --shard 1/3 -e "$W rows=$D/d1.csv"
expect_exit 0 $KS -v $V --shard 2/3 -e "$W rows=$D/d2.csv"
expect_exit 0 $KS -v $V --shard 3/3 -e "$W rows=$D/d3.csv"
{ cat $D/d1.csv; tail -n +2 $D/d2.csv; tail -n +2 $D/d3.csv; } | cmp -s - $D/doe.csv || fail "3 shards of a doe keep=parts differ"

# the MacPherson strut and the semi-trailing arm: assembled
expect_exit 0 $KS -v vehicles/macpherson.lua --json -e 'mc 60 tol=1 quantities=toe_FL,camber_FL,kpi_FL' \
  -e 'set FL.N3 dy=1 keep=parts' -e "$G"
out > $D/mac.jsonl
expect_exit 0 $KS -v vehicles/semi_trailing.lua --json -e "mc 60 tol=1 quantities=toe_RL,camber_RL rows=$D/semi.csv" \
  -e 'set RL.NA dz=1 keep=parts' -e 'geometry RL'
out > $D/semi.jsonl
D=$D ks_lua <<'LUA' || fail "MacPherson and semi-trailing arm assembled"
local t = dofile("tests/rows.lua")
local m, s = t.lines(os.getenv("D") .. "/mac.jsonl"), t.lines(os.getenv("D") .. "/semi.jsonl")
assert(m[1].failed == 0 and m[1].statistics.toe_FL.sd > 0.01 and m[1].statistics.kpi_FL.sd > 0.01, "MacPherson scatters")
assert(math.abs(m[3].corners.FL.camber_deg) > 0.01, "MacPherson: the top mount moved leans the strut")
assert(s[1].failed == 0 and s[1].statistics.toe_RL.sd > 0.01 and s[1].statistics.camber_RL.sd > 0.01,
  "semi-trailing arm scatters")
assert(math.abs(s[3].corners.RL.camber_deg - 0) > 1e-4 or math.abs(s[3].corners.RL.toe_deg) > 1e-4,
  "semi-trailing: a pivot moved turns the arm")
LUA
head -n 1 $D/semi.csv | grep -q ',d_RL_NA@carrier_x_mm,d_RL_NA@carrier_y_mm,d_RL_NA@carrier_z_mm,d_RL_NB@carrier_x_mm,' \
  || fail "the arm's pivots on the arm scatter: $(head -c 400 $D/semi.csv)"
# a spring through a rocker: the rocker a part, the pushrod a link of its
# length; mc's default scatters the motion ratio and the static toe and
# camber; set keep=parts turns the rocker to close the pushrod (N51 +1 mm z:
# the spring installed at 180.266533 mm, the test's own closure in
# unit_assemble), the built corner is the new design (its rocker angle 0)
F=vehicles/fs_pushrod.lua
expect_exit 0 $KS -v $F --json -e "mc 100 quantities=ratio_FL,ratio_RL,toe_FL,camber_FL,toe_RL,camber_RL rows=$D/fs.csv" \
  -e "mc summary $D/fs.csv" \
  -e 'geometry FL' -e 'set FL.N51 dz=1 keep=parts' -e 'geometry FL' -e 'show hardpoints' -e 'undo' -e 'geometry FL'
out > $D/fs.jsonl
D=$D ks_lua <<'LUA' || fail "a rocker corner assembled: mc's scatter, set keep=parts"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("D") .. "/fs.jsonl")
local mc, sum, g0, g1, hp, back = r[1], r[2], r[3].corners.FL, r[5].corners.FL, r[6].hardpoints.FL, r[8].corners.FL
assert(mc.keep == "parts" and mc.failed == 0 and mc.solved == 100, "mc keep=parts on the rockers: all solved")
-- 164 of the corners' points, links and copies, each rocker's pushrod length
-- and its three body mounts (its axis's two and the spring's)
assert(mc.coordinates == 204, "204 coordinates: " .. mc.coordinates)
for k, v in pairs(mc.statistics.ratio_FL) do assert(sum.statistics.ratio_FL[k] == v, "mc summary: ratio_FL " .. k) end
for _, q in ipairs({ "ratio_FL", "ratio_RL" }) do
  assert(mc.statistics[q].sd > 1e-4, q .. " scatters: " .. mc.statistics[q].sd)
end
for _, q in ipairs({ "toe_FL", "camber_FL", "toe_RL", "camber_RL" }) do
  assert(mc.statistics[q].sd > 0.01, q .. " scatters: " .. mc.statistics[q].sd)
end
local function near(a, b, tol, what) assert(math.abs(a - b) <= tol, string.format("%s: %.9f, want %.9f", what, a, b)) end
near(g0.spring_length_mm, math.sqrt(180 ^ 2 + 10 ^ 2), 1e-9, "the design's spring")
near(g1.spring_length_mm, 180.266533, 5e-7, "N51 +1 z: the spring's installed length")
near(g1.rocker_angle_deg, 0, 1e-9, "the built rocker is the new design's")
assert(math.abs(g1.motion_ratio - g0.motion_ratio) > 1e-4, "the motion ratio moved")
local function dist(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end
near(dist(hp["rocker.rod1"], hp["rocker.rod2"]), dist({ 800, 520, 135 }, { 800, 250, 420 }), 1e-9, "the pushrod's length")
assert(dist(hp["rocker.rod2"], { 800, 250, 420 }) > 1e-3, "the rocker's rod point turned")
near(hp["rocker.axis1"][3], 380, 0, "the rocker's axis on its mounts")
near(back.spring_length_mm, g0.spring_length_mm, 0, "undo")
LUA
for c in FL FR RL RR; do
  head -n 1 $D/fs.csv | grep -q ",d_${c}_rocker.rod_l_mm" || fail "$c's pushrod's length column: $(head -n 1 $D/fs.csv)"
  for m in axis1_x axis2_y spring2_z; do
    head -n 1 $D/fs.csv | grep -q ",d_${c}_rocker.${m}_mm" || fail "$c's rocker mount column $m: $(head -n 1 $D/fs.csv)"
  done
done

# a spring on a link (the paper's rear with spring_on = "link", as
# tests/cli/ulink.sh): the link keeps its shape, N1 moves with it
sed 's/^  rear = multilink {$/  rear = multilink { spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },/' \
  $V > $D/link.lua
grep -q 'spring_link' $D/link.lua || fail "the test's vehicle has no link spring"
expect_exit 0 $KS -v $D/link.lua --json -e 'mc 60 tol=1 quantities=toe_RL,camber_RL,ratio_RL' -e 'show hardpoints' \
  -e 'set RL.N9 dy=1 keep=parts' -e 'show hardpoints' -e 'geometry RL'
out > $D/link.jsonl
D=$D ks_lua <<'LUA' || fail "a link-spring corner assembled"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("D") .. "/link.jsonl")
local mc, h0, h1 = r[1], r[2].hardpoints.RL, r[4].hardpoints.RL
assert(mc.keep == "parts" and mc.failed == 0, "mc keep=parts on the link spring: all solved")
for _, q in ipairs({ "toe_RL", "camber_RL", "ratio_RL" }) do
  assert(mc.statistics[q].sd > 1e-4, q .. " scatters: " .. mc.statistics[q].sd)
end
local function dist(a, b) return math.sqrt((a[1] - b[1]) ^ 2 + (a[2] - b[2]) ^ 2 + (a[3] - b[3]) ^ 2) end
-- N1 rides on the link N12-N13: its distances to both ends kept, yet it moved
for _, e in ipairs({ "N12", "N13" }) do
  assert(math.abs(dist(h1.N1, h1[e]) - dist(h0.N1, h0[e])) < 1e-7, "N1 to " .. e .. " kept")
end
assert(dist(h1.N1, h0.N1) > 1e-3, "N1 moved with the link")
assert(r[5].corners.RL.spring_on == "link", "still on the link")
LUA
expect_exit 0 $KS -v $F -e 'mc 10 quantities=roll keep=points'
finish
