# A spring on a multi-link's link (spring_on = "link", held to the body by a
# universal joint): the vehicle file reads and saves it to the bit, and the
# commands that do not model it yet refuse it by name (unit_ulink holds its
# figures against an independent closure).
. tests/lib.sh
scratch ulink
sed 's/^  rear = multilink {$/  rear = multilink { spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },/' \
  $V > "$T/link.lua"
grep -q 'spring_link' "$T/link.lua" || fail "the test's vehicle has no link spring"
expect_exit 0 $KS -v "$T/link.lua" --json -e 'show corners' -e "save $T/back.lua"
out | sed -n 1p > "$T/a.json"
expect_exit 0 $KS -v "$T/back.lua" --json -e 'show corners'
out | sed -n 1p > "$T/b.json"
cmp -s "$T/a.json" "$T/b.json" || fail "save then load changed the link spring's corners"
grep -q 'spring_link = "N12"' "$T/back.lua" || fail "save does not write spring_link"
# the link moves the spring's line: RL's ratio is not the carrier spring's 0.8408
ks_lua <<LUA || fail "the link spring's ratio is the carrier spring's"
local json = dofile("tests/json.lua")
local f = io.open("$T/a.json"); local r = json.decode(f:read("a")); f:close()
assert(math.abs(r.corners.RL.motion_ratio - 0.8408) > 0.01, "RL ratio " .. r.corners.RL.motion_ratio)
assert(math.abs(r.corners.FL.motion_ratio - 0.8600) < 5e-5, "FL unchanged")
LUA
bad() { re=$1; shift; expect_exit 1 $KS -v "$T/link.lua" "$@"; expect_err_match "$re"; }
bad 'forces: rear corner RL: a spring on a link \(spring_on = "link"\) is not in the link forces yet' -e 'forces RL fz=1000'
bad 'compliance: rear corner RL: a spring on a link \(spring_on = "link"\) is not in the compliance yet' -e 'compliance RL'
bad 'opt strut rear: rear: the spring sits on a link' -e 'opt strut rear'
finish
