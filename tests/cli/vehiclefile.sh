# vehicle files: descriptive aliases, comments, explicit (asymmetric) corners
. tests/lib.sh
# the lines of the front and rear constructors (and of N4) in the paper's vehicle
FL=$(grep -n 'front = double_wishbone' "$V" | cut -d: -f1); RL=$(grep -n 'rear = multilink' "$V" | cut -d: -f1)
N4=$(grep -n 'N4 = {1330' "$V" | cut -d: -f1)
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
expect_exit 0 $KS -v $V --json -e 'analyze 3'
out > "$d/base.json"
# the same vehicle with the front hardpoints under their aliases
sed -e 's/N1 = {1340/strut_lower = {1340/; s/N3 = {1401.5/strut_upper = {1401.5/; s/N4 = {1330/upper_ball_joint = {1330/' \
    -e 's/N51 = {1294/upper_arm_rear = {1294/; s/N52 = {1509/upper_arm_front = {1509/; s/N6 = {1220/tie_rod_outer = {1220/' \
    -e 's/N7 = {1185/tie_rod_inner = {1185/; s/N8 = {1359.5/lower_ball_joint = {1359.5/; s/N91 = {1007/lower_arm_rear = {1007/' \
    -e 's/N92 = {1334/lower_arm_front = {1334/; s/contact = {1360/contact_point = {1360/' "$V" > "$d/alias.lua"
grep -q 'upper_arm_front' "$d/alias.lua" || fail "alias file not made"
expect_exit 0 $KS -v "$d/alias.lua" --json -e 'analyze 3'
cmp -s "$d/base.json" /tmp/ks_out.$$ || fail "aliases give another model"
# an alias and its N-name together are refused
sed -e 's/N1 = {1340, 650, 205},/N1 = {1340, 650, 205}, strut_lower = {1340, 650, 205},/' "$V" > "$d/twice.lua"
expect_exit 1 $KS -v "$d/twice.lua" -e analyze
expect_err_match "twice.lua:$(line_of "$d/twice.lua" ' N1 ='): front corner FL: N1 is given twice"
# an explicit right-front corner with another upper strut mount
sed -e 's/^}$/  FR = double_wishbone { contact = {1360, -770, 0}, spring = 30, N1 = {1340, -650, 205}, N3 = {1401.5, -420, 700}, N4 = {1330, -664.5, 687}, N51 = {1294, -420, 666}, N52 = {1509, -420, 678}, N6 = {1220, -702.5, 336.8}, N7 = {1185, -370, 332}, N8 = {1359.5, -736.7, 202}, N91 = {1007, -367.5, 219}, N92 = {1334, -353.5, 212} },\n}/' "$V" > "$d/asym.lua"
expect_exit 0 $KS -v "$d/asym.lua" --json -e 'analyze 3' -e 'set FR.N3 1401.5 -420 672' -e 'analyze 3'
out > "$d/asym.json"
ks_lua "$d/asym.json" "$d/base.json" <<'LUA' || fail "explicit corner"
local json = dofile("tests/json.lua")
local lines = {}
for l in io.lines(arg[1]) do lines[#lines + 1] = json.decode(l) end
local base = json.decode(io.lines(arg[2])())
local a, b = lines[1], lines[3]
assert(a.corners.FL.K == base.corners.FL.K, "FL unchanged")
assert(math.abs(a.corners.FR.K - base.corners.FR.K) > 0.1, "FR has its own strut mount: " .. a.corners.FR.K)
assert(a.lambda[1] ~= base.lambda[1] or a.dl[1] ~= base.dl[1], "the asymmetry reaches the vehicle")
-- moved back to the mirror position, the explicit corner equals the mirrored one
assert(math.abs(b.corners.FR.K - base.corners.FR.K) < 1e-12, "FR back at the mirror")
LUA
# undo of a load brings back the vehicle and the file it came from
cp "$V" "$d/other.lua"
expect_exit 0 $KS -v $V --json -e "load $d/other.lua" -e undo -e 'show vehicle' -e redo -e 'show vehicle'
out | sed -n 3p | grep -q "\"file\":\"$V\"" || fail "undo of load: $(out | sed -n 3p | head -c 200)"
out | sed -n 5p | grep -q "\"file\":\"$d/other.lua\"" || fail "redo of load: $(out | sed -n 5p | head -c 200)"
# save writes a file that loads back to the identical model, whatever the
# name holds and however many digits a coordinate needs
sed -e 's/name = "Zhou, Kim & Choi 2020, Tables 1-3"/name = "a\\rb\\1\\"q\\\\"/' "$V" > "$d/odd.lua"
expect_exit 0 $KS -v "$d/odd.lua" --json -e 'set FL.N3 1401.5 420.30000000000007 672.1' -e "save $d/saved.lua" -e 'show hardpoints'
out | sed -n 3p > "$d/before.json"
expect_exit 0 $KS -v "$d/saved.lua" --json -e 'show hardpoints' -e 'show vehicle'
out | sed -n 1p > "$d/after.json"
cmp -s "$d/before.json" "$d/after.json" || fail "save/load round trip: $(diff "$d/before.json" "$d/after.json" | head -c 300)"
out | sed -n 2p | grep -qF '"name":"a\rb\u0001\"q\\"' || fail "odd name: $(out | sed -n 2p | grep -o '"name":"[^,]*')"
grep -q '420.30000000000007' "$d/saved.lua" || fail "17 digits where they are needed"
grep -q 'N6 = {1220, 702.5, 336.8}' "$d/saved.lua" || fail "the shortest digits otherwise"
finish
