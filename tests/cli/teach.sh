# Teaching: show screw FL takes the paper front-left's S_H apart
# (pitch 1071.08 mm/rad, its axis 3473.92 mm from the contact point, five
# reciprocal products below 1e-9, ratio 0.8600 and K 22.1871 N/mm from
# r_s.S_H / r_H.S_H); explain analyze matches its golden file (the paper's
# eqs. 12-35 with the live numbers); explain corner and opt, and help terms,
# the glossary; every line at most 80 columns.
. tests/lib.sh
scratch teach
export KINESTAT_INIT=
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "show screw FL"
local r = kinestat.show("screw", "FL")
local function near(x, y, e) return math.abs(x - y) < e end
assert(r.corner == "FL", r.corner)
assert(near(r.SH.pitch, 1071.08, 0.005), "pitch " .. r.SH.pitch)
assert(near(r.SH.distance_P, 3473.92, 0.005), "distance " .. r.SH.distance_P)
assert(near(r.SH.v[1], 423.7947, 5e-5) and near(r.SH.w[1], 0.7293, 5e-5), "S_H")
local n = 0
for k, w in pairs(r.wrenches) do
  n = n + 1
  assert(math.abs(w.reciprocal) < 1e-9, "s_" .. k .. " . S_H = " .. w.reciprocal)
end
assert(n == 5, n .. " wrenches")
assert(r.wrenches["5"].link == "N6-N7" and r.wrenches["1"].chain == "arm", "the links")
assert(near(r.ratio.rs_SH / r.ratio.rH_SH, r.ratio.motion_ratio, 1e-12), "the ratio is r_s.S_H / r_H.S_H")
assert(near(r.ratio.motion_ratio, 0.8600, 5e-5) and near(r.ratio.K, 22.1871, 5e-5), "ratio and K")
-- the rear-left multi-link: the paper's other screw (pitch -139 mm/rad)
local rl = kinestat.show("screw", "RL")
assert(near(rl.SH.pitch, -139, 0.5), "RL pitch " .. rl.SH.pitch)
assert(near(rl.ratio.K, 21.2105, 5e-5), "RL K")
LUA
expect_exit 0 "$KS" "$V" -e 'show screw FL'
expect_out_match '^  pitch h = w\.v \(advance per radian\) +1071\.0830 +mm/rad$'
expect_out_match '^  s_k \. S_H \(mm\) +0\.0000 +0\.0000 +0\.0000 +0\.0000 +0\.0000$'
expect_out_match '^  motion ratio = r_s\.S_H / r_H\.S_H +0\.8600$'
# explain analyze: the golden file, line for line
expect_exit 0 "$KS" "$V" -e 'explain analyze'
diff tests/data/explain_analyze.txt /tmp/ks_out.$$ > "$T/diff" || fail "explain analyze differs from tests/data/explain_analyze.txt: $(head -20 "$T/diff")"
grep -q '^  numbers  FL: S_H = (423\.7947, -167\.2634, 2222\.1903; 0\.7293, -0\.6166, 0\.2965);$' /tmp/ks_out.$$ || fail "explain: S_H"
grep -q 'roll q4 =$' /tmp/ks_out.$$ && grep -q '0\.0531 rad = 3\.0445 deg' /tmp/ks_out.$$ || fail "explain: the roll 3.0445 deg"
# the golden file holds the paper's figures itself
grep -q 'K = (42\.8502, -20\.6631, -20\.9350)' tests/data/explain_analyze.txt || fail "the golden file lacks the stiffness matrix"
grep -q 'lambda = (1753\.2468, -1753\.2468, 0\.0000) N' tests/data/explain_analyze.txt || fail "the golden file lacks lambda"
grep -q 'n = (-0\.9870, 0\.9870, 1\.0000)' tests/data/explain_analyze.txt || fail "the golden file lacks n (-0.987, 0.987, 1)"
grep -q 'dl = (40\.9157, -40\.9157, 40\.3843) mm' tests/data/explain_analyze.txt || fail "the golden file lacks dl (40.92, -40.92, 40.38) mm"
# explain corner walks the 6 iterations to 3.0526 deg; explain opt to K 29.1917
expect_exit 0 "$KS" "$V" -e 'explain corner 3'
expect_out_match 'converged after 6 iterations: roll 3\.0526 deg'
[ "$(grep -c '^[0-9]*\. The next iteration$' /tmp/ks_out.$$)" = 5 ] || fail "explain corner: not 5 further iterations"
expect_exit 0 "$KS" "$V" -e 'explain opt'
expect_out_match 'K 22\.1871 -> 29\.1917 N/mm \(\+31\.57 %\)'
# at AY = 0 nothing moves: every figure of it reads 0, never -0.0000
expect_exit 0 "$KS" "$V" -e 'explain corner 0' -e 'explain analyze 0'
expect_out_match 'converged after 0 iterations: roll 0\.0000 deg, pitch 0\.0000 deg,'
out | grep -Eo -- '-0\.0+([^0-9]|$)' | head -3 | grep -q . && fail "explain at AY 0: a -0: $(out | grep -Eo -- '.{40}-0\.0+([^0-9]|$)' | head -3)"
# with the front strut on the lower arm, explain opt shows the optimiser's
# own K and gradient: the motion ratio's strut rate is the arm's (K = ks
# ratio^2 holds in the line), and dK/dN1, dK/dN3 are sens's derivatives of
# K_FL to the digits shown (they were those of the carrier's twist)
sed 's/spring_on = "carrier"/spring_on = "lower_arm"/' "$V" > "$T/arm.lua"
grep -q 'spring_on = "lower_arm",' "$T/arm.lua" || fail "no arm-mounted vehicle made"
expect_exit 0 "$KS" -v "$T/arm.lua" --json -e 'explain opt'
out > "$T/explain_arm.json"
expect_exit 0 "$KS" -v "$T/arm.lua" --json -e 'sens K_FL side=left top=100'
out > "$T/sens_arm.json"
"$KS" -s /dev/stdin "$T/explain_arm.json" "$T/sens_arm.json" <<'LUA' || fail "explain opt on the arm-mounted strut"
local json = dofile("tests/json.lua")
local function read(f) local h = assert(io.open(f)); local t = h:read("a"); h:close(); return json.decode(t) end
local ex, sens = read(arg[1]), read(arg[2])
local function nums(s) local t = {} for x in s:gmatch("-?%d+%.%d+") do t[#t + 1] = tonumber(x) end return t end
local kline, grad
for _, st in ipairs(ex.steps) do
  local n = st.numbers or ""
  if n:match("K = 30 x") then kline = nums(n) end
  if n:match("dK/dN1") then grad = nums(n) end
end
assert(kline and grad, "explain opt: no K line or no gradient")
-- K = ks (strut rate / wheel rate)^2
assert(math.abs(30 * (kline[1] / kline[2]) ^ 2 - kline[3]) < 1e-3, "K line " .. table.concat(kline, " "))
assert(math.abs(kline[3] - 13.7712) < 5e-5, "K " .. kline[3])
local d = {}
for _, r in ipairs(sens.rows) do d[r.point .. "." .. r.axis] = r.derivative end
local want = { d["FL.N1.x"], d["FL.N1.y"], d["FL.N1.z"], d["FL.N3.x"], d["FL.N3.y"], d["FL.N3.z"] }
for i = 1, 6 do
  assert(want[i] and math.abs(grad[i] - want[i]) < 5e-5, ("gradient %d: %s, sens %s"):format(i, grad[i], want[i]))
end
LUA
# the glossary
expect_exit 0 "$KS" "$V" -e 'help terms'
for t in twist wrench 'reciprocal product' pitch 'screw axis' 'motion ratio' 'wheel rate K' 'roll axis S_r' 'roll centre' 'jacking force' signs \
    'side-view slope' anti-dive 'roll steer' 'ride rate'; do
  grep -q "^  $t  " /tmp/ks_out.$$ || fail "help terms lacks '$t'"
done
expect_out_match 'AY > 0 is a left turn'
# a wrong topic: the usage with the accepted words
expect_exit 1 "$KS" "$V" -e 'explain sweep'
expect_err_match "explain: unknown topic 'sweep' \(accepted: analyze, corner, opt, anti\)"
expect_exit 1 "$KS" "$V" -e 'show screw XX'
expect_err_match "show screw: unknown axle or corner 'XX'"
# at most 80 columns, all of it
"$KS" "$V" -e 'show screw FL' -e 'show screw RR' -e 'explain analyze' -e 'explain corner' -e 'explain opt' -e 'explain anti' \
  -e 'help terms' > "$T/all"
awk 'length($0) > 80 { print; bad = 1 } END { exit bad }' "$T/all" || fail "lines wider than 80 columns"
finish
