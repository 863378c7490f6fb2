# The forces of the parts as study quantities: each corner's spring force
# (spring_force_FL, N, compression +) and its largest link force
# (max_link_force_FL, N, the largest |force| over its two-force links) at
# the cornering equilibrium at AY are what forces gives after corner AY,
# on the paper's car and on a strut, a rocker, an arm-mounted spring and a
# spring on a link; sens's derivative is the central difference of forces'
# spring force, the points moved here with set; mc's and doe's rows hold
# them, each row checked against set + corner + forces; opt meets a
# spring-force target, checked the same way; a corner held by joints at the
# body alone (a semi-trailing arm) has no link force and says so.
. tests/lib.sh
scratch quantity_forces
# run NAME ARGS...: kinestat --json ARGS..., its last record into $T/NAME.json
run() { n=$1; shift; expect_exit 0 "$KS" --json "$@"; out | tail -1 > "$T/$n.json"; }

# the checks' helpers: a record read, a figure near another, a corner's largest |link force|
cat > "$T/lib.lua" <<'LUA'
local json = dofile("tests/json.lua")
local T = os.getenv("T")
local function read(name) return json.decode(assert(io.open(T .. "/" .. name)):read("l")) end
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.9g, want %.9g", what, a, b)) end
local function maxlink(corner)
  local m
  for _, l in pairs(corner.links) do m = math.max(m or 0, math.abs(l.force_N)) end
  return m
end
return json, T, read, near, maxlink
LUA

# the value now, and forces after corner, at AY 3 (the default) and 5
run sens3 -v $V -e 'sens spring_force_FL top=200' -e 'sens max_link_force_RR top=200'
out | tail -2 | head -1 > "$T/sens3.json"; out | tail -1 > "$T/sensrr.json"
run forces3 -v $V -e 'corner 3' -e forces
run sens5 -v $V -e 'sens spring_force_RL 5 top=1'
run forces5 -v $V -e 'corner 5' -e forces
# the central difference of forces' spring over front.N92 z +-0.5 mm (both sides mirrored, as sens moves them)
run plus -v $V -e 'set front.N92 1334 353.5 212.5' -e 'corner 3' -e forces
run minus -v $V -e 'set front.N92 1334 353.5 211.5' -e 'corner 3' -e forces
# the other corner types: a MacPherson strut, a pushrod's rocker, the
# spring on the lower arm, the spring on a link held by a universal joint
sed 's/spring_on = "carrier"/spring_on = "lower_arm"/' $V > "$T/arm.lua"
sed 's/^  rear = multilink {$/  rear = multilink { spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },/' \
  $V > "$T/link.lua"
grep -q 'spring_on = "lower_arm"' "$T/arm.lua" && grep -q 'spring_link' "$T/link.lua" || fail "the test's vehicles were not made"
for car in vehicles/macpherson.lua vehicles/fs_pushrod.lua "$T/arm.lua" "$T/link.lua"; do
  b=$(basename "$car" .lua)
  expect_exit 0 "$KS" -v "$car" --json -e 'sens spring_force_FL top=1' -e 'sens max_link_force_FL top=1' \
    -e 'sens spring_force_RR top=1' -e 'sens max_link_force_RR top=1' -e 'corner 3' -e forces
  out | tail -6 > "$T/kind_$b.jsonl"
done
T=$T ks_lua <<'LUA' || fail "the force quantities are not forces' figures"
local json, T, read, near, maxlink = dofile(os.getenv("T") .. "/lib.lua")
local s, rr, f = read("sens3.json"), read("sensrr.json"), read("forces3.json")
assert(s.quantity == "spring_force_FL" and s.unit == "N/mm" and s.ay == 3, "sens spring_force_FL at AY 3")
near(s.value, f.corners.FL.spring.force_N, 1e-9, "spring_force_FL")
near(s.value, -989.6990, 5e-5, "spring_force_FL (the paper's car at 3 m/s^2)")
near(rr.value, maxlink(f.corners.RR), 1e-9, "max_link_force_RR")
-- the central difference of forces' spring force
local p, m = read("plus.json"), read("minus.json")
local cd = (p.corners.FL.spring.force_N - m.corners.FL.spring.force_N) / 1.0
local got
for _, r in ipairs(s.rows) do if r.point == "front.N92" and r.axis == "z" then got = r.derivative end end
assert(got, "sens ranks front.N92 z")
near(got, cd, 1e-6, "d spring_force_FL / d front.N92 z")
assert(math.abs(cd) > 1, "front.N92 z moves the FL spring: " .. cd .. " N/mm")
local s5, f5 = read("sens5.json"), read("forces5.json")
assert(s5.ay == 5, "sens at AY 5")
near(s5.value, f5.corners.RL.spring.force_N, 1e-9, "spring_force_RL at AY 5")
assert(math.abs(s5.value - f.corners.RL.spring.force_N) > 100, "the AY is the sens's")
-- the corner types
for _, b in ipairs({ "macpherson", "fs_pushrod", "arm", "link" }) do
  local r = {}
  for l in io.lines(T .. "/kind_" .. b .. ".jsonl") do r[#r + 1] = json.decode(l) end
  assert(#r == 6, b .. ": six records")
  local fc = r[6].corners
  near(r[1].value, fc.FL.spring.force_N, 1e-9, b .. " spring_force_FL")
  near(r[2].value, maxlink(fc.FL), 1e-9, b .. " max_link_force_FL")
  near(r[3].value, fc.RR.spring.force_N, 1e-9, b .. " spring_force_RR")
  near(r[4].value, maxlink(fc.RR), 1e-9, b .. " max_link_force_RR")
  assert(r[2].value > 10 and r[4].value > 10, b .. ": links that carry the load")
end
LUA

# a corner without links: the quantity's failure, named
expect_exit 1 "$KS" -v vehicles/semi_trailing.lua -e 'sens max_link_force_RL'
expect_err_match '^kinestat: sens: max_link_force_RL of the model as it is: max_link_force_RL: the rear corner RL has no two-force link \(joints at the body hold its carrier: forces gives their loads\)$'
expect_exit 0 "$KS" -v vehicles/semi_trailing.lua -e 'sens spring_force_RL top=1'
expect_out_match '^quantity +spring_force_RL$'

# doe's rows and mc's: the columns, each row what set + corner + forces give
run doe -v $V -e "doe front.N3.z 620 700 80 quantities=spring_force_FL,max_link_force_FL rows=$T/doe.csv"
head -1 "$T/doe.csv" | grep -qx 'variant,spring_force_FL_N,max_link_force_FL_N,front_N3_z_mm' || fail "doe's columns: $(head -1 "$T/doe.csv")"
run d620 -v $V -e 'set front.N3 1401.5 420 620' -e 'corner 3' -e forces
run d700 -v $V -e 'set front.N3 1401.5 420 700' -e 'corner 3' -e forces
run mc -v $V -e "mc 2 seed=2 tol=2 points=FL.N3 keep=points quantities=spring_force_FL,max_link_force_FL rows=$T/mc.csv"
head -1 "$T/mc.csv" | grep -qx 'sample,spring_force_FL_N,max_link_force_FL_N,d_FL_N3_x_mm,d_FL_N3_y_mm,d_FL_N3_z_mm' ||
  fail "mc's columns: $(head -1 "$T/mc.csv")"
for k in 1 2; do
  xyz=$(awk -F, -v k=$k 'NR == k + 1 { printf "%.6f %.6f %.6f", 1401.5 + $4, 420 + $5, 672 + $6 }' "$T/mc.csv")
  run mc$k -v $V -e "set FL.N3 $xyz" -e 'corner 3' -e forces
done
T=$T ks_lua <<'LUA' || fail "doe's and mc's rows are not forces' figures"
local json, T, read, near, maxlink = dofile(os.getenv("T") .. "/lib.lua")
local function csv(name)
  local rows = {}
  for l in io.lines(T .. "/" .. name) do
    local r = {}
    for x in l:gmatch("[^,]+") do r[#r + 1] = tonumber(x) or x end
    rows[#rows + 1] = r
  end
  return rows
end
local d = read("doe.json")
assert(#d.rows == 2, "two doe variants")
for k, z in ipairs({ 620, 700 }) do
  local f = read("d" .. z .. ".json").corners.FL
  assert(d.rows[k].front_N3_z_mm == z, "variant " .. k)
  near(d.rows[k].spring_force_FL_N, f.spring.force_N, 1e-9, "doe spring_force_FL at N3 z " .. z)
  near(d.rows[k].max_link_force_FL_N, maxlink(f), 1e-9, "doe max_link_force_FL at N3 z " .. z)
end
local c = csv("doe.csv")
near(c[2][2], d.rows[1].spring_force_FL_N, 1e-9, "the doe rows file")
-- mc: its deviations written to 6 decimals, the spring's derivative < 1 N/mm
local m = csv("mc.csv")
assert(#m == 3, "two mc samples")
for k = 1, 2 do
  local f = read("mc" .. k .. ".json").corners.FL
  near(m[k + 1][2], f.spring.force_N, 1e-4, "mc sample " .. k .. " spring_force_FL")
  near(m[k + 1][3], maxlink(f), 1e-4, "mc sample " .. k .. " max_link_force_FL")
end
assert(m[2][2] ~= m[3][2], "the samples differ")
LUA

# opt meets a spring-force target by moving the top mounts in z
# (-989.70 N now; -987 N lies inside the strut box, near z = 617 mm)
run opt -v $V -e 'opt points=front.N3.z targets=spring_force_FL=-987'
z=$(T=$T ks_lua <<'LUA'
local r = dofile("tests/json.lua").decode(assert(io.open(os.getenv("T") .. "/opt.json")):read("l"))
assert(r.met and r.targets[1].quantity == "spring_force_FL" and r.points[1].point == "front.N3", "opt met")
io.write(string.format("%.10f", r.points[1].after))
LUA
) || fail "opt did not meet spring_force_FL=-987"
run check -v $V -e "set front.N3 1401.5 420 $z" -e 'corner 3' -e forces
T=$T Z=$z ks_lua <<'LUA' || fail "opt's spring force is not forces' after set + corner"
local r = dofile("tests/json.lua").decode(assert(io.open(os.getenv("T") .. "/check.json")):read("l"))
local f, z = r.corners.FL.spring.force_N, tonumber(os.getenv("Z"))
assert(math.abs(f + 987) < 1e-3, string.format("FL spring %.6f N at N3 z %.4f, want -987", f, z))
assert(math.abs(r.corners.FR.spring.force_N - f) > 1, "FR is not FL's (the car corners)")
assert(math.abs(z - 616.6312) < 5e-4, "N3 z " .. z .. ", want 616.6312 (the synthesis chapter's figure)")
LUA
finish
