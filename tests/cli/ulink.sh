# A spring on a multi-link's link (spring_on = "link", held to the body by a
# universal joint): the vehicle file reads and saves it to the bit; forces
# take the link's own balance (its universal joint's force and couple),
# compliance the spring through the link, opt strut its seat on the link,
# and a bar's drop link may sit on
# the same link (unit_ulink holds their figures against an independent
# closure and virtual work).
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
# forces: a vertical load at P at the design position: the spring's force is
# fz over the motion ratio (virtual work), the link's universal joint reported
expect_exit 0 $KS -v "$T/link.lua" --json -e 'forces RL fz=1000'
out | sed -n 1p > "$T/f.json"
ks_lua <<LUA || fail "forces on the link spring"
local json, t = dofile("tests/json.lua"), dofile("tests/rows.lua")
local f = io.open("$T/f.json"); local r = json.decode(f:read("a")); f:close()
f = io.open("$T/a.json"); local c = json.decode(f:read("a")); f:close()
t.near(r.spring.force_N, 1000 / c.corners.RL.motion_ratio, 1e-6 * r.spring.force_N, "spring")
assert(r.spring.line == "N1-N3, N1 on the link N12-N13", r.spring.line)
assert(r.ujoint and r.ujoint.couple_magnitude_Nmm > 0, "no universal joint")
assert(r.links["N12-N13"] == nil, "the link that carries the spring is no two-force member")
assert(r.residual_N < 1e-6 and r.residual_Nmm < 1e-3, "residual")
LUA
# compliance: with bushings, the spring through the link differs from the
# same spring with N1 a carrier point
sed 's/^  rear = multilink {/& bushing = 2000, /' "$T/link.lua" > "$T/bush.lua"
sed 's/spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },//' "$T/bush.lua" > "$T/bush_c.lua"
expect_exit 0 $KS -v "$T/bush.lua" --json -e 'compliance RL'
out | sed -n 1p > "$T/c1.json"
expect_exit 0 $KS -v "$T/bush_c.lua" --json -e 'compliance RL'
out | sed -n 1p > "$T/c0.json"
cmp -s "$T/c1.json" "$T/c0.json" && fail "the link spring's compliance is the carrier spring's"
# a bar's drop link on the spring's link: read, saved, and refused without the spring on a link
sed 's/^  rear = multilink {/& antiroll_bar = { pivot = {-1000, 560, 420}, arm = {-1120, 600, 420}, link = {-1121.4, 609.8, 240}, rate = 20, link_on = "link" }, /' \
  "$T/link.lua" > "$T/bar.lua"
expect_exit 0 $KS -v "$T/bar.lua" --json -e 'show corners' -e "save $T/bar_back.lua" -e 'forces RL fz=1000'
grep -q 'link_on = "link"' "$T/bar_back.lua" || fail "save does not write the drop link on the link"
expect_exit 0 $KS -v "$T/bar_back.lua" --json -e 'show corners'
sed 's/^  rear = multilink {/& antiroll_bar = { pivot = {-1000, 560, 420}, arm = {-1120, 600, 420}, link = {-1121.4, 609.8, 240}, rate = 20, link_on = "link" }, /' \
  $V > "$T/bar_c.lua"
expect_exit 1 $KS -v "$T/bar_c.lua" -e 'show corners'
expect_err_match 'antiroll_bar.link_on: "link" puts the drop link on the spring.s link'
# opt strut moves the spring's seat on the link and its body mount in their
# boxes: K before is the link spring's (4.5131, unit_ulink's closure), after
# the optimum that unit_ulink's own search of the box finds, 150.9193 N/mm
expect_exit 0 $KS -v "$T/link.lua" --json -e 'opt strut rear'
out | sed -n 1p > "$T/o.json"
ks_lua <<LUA || fail "opt strut on the link spring"
local json, t = dofile("tests/json.lua"), dofile("tests/rows.lua")
local f = io.open("$T/o.json"); local r = json.decode(f:read("a")); f:close()
t.near(r.K_before, 4.5131, 5e-5, "K before")
t.near(r.K_after, 150.9193, 5e-4, "K after")
assert(r.on_bounds == "N1.x=min N1.y=min N1.z=min N3.y=max N3.z=max", r.on_bounds)
LUA
finish
