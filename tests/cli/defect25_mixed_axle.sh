#!/bin/sh
# tests/cli/defect25_mixed_axle.sh - on an axle with a double wishbone FL
# and an explicit multi-link FR, set front.N4 mirrored the double wishbone's
# upper ball joint onto the multi-link's N4, another joint (link 1's outer
# end).  A point is mirrored only where both sides are of one type: here set
# front.N4 is refused with a message naming both corners and their types and
# what to type instead, the model is unchanged (every hardpoint, no undo
# step); set FL.N4 and set FR.N4 each move their own corner only, and on the
# rear axle (both multi-links) rear.N4 still mirrors.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect25
# the paper's vehicle with an FR of its own: its rear multi-link, mirrored
# and moved forward by the wheelbase
{ cat <<'EOS'
local function fr(p) return { p[1] + 2700, -p[2], p[3] } end
EOS
  sed -e 's/^return vehicle {/local v = {/' -e '$d' "$V"
  cat <<'EOS'
}
local r = { contact = {-1340, 760, 0}, wheel_center = {-1340, 760, 300}, spindle = {-1340, 660, 300},
  N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9}, N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
  N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9}, N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
  N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9}, N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9} }
local c = { spring = 30 }
for k, p in pairs(r) do c[k] = fr(p) end
v.FR = multilink(c)
return vehicle(v)
EOS
} > "$T/mixed.lua"
expect_exit 0 "$KS" -v "$T/mixed.lua" --json -e 'show hardpoints'
expect_out_match '"FL":\{"type":"double_wishbone".*"FR":\{"type":"multilink"'
msg='^kinestat: set front\.N4: the front axle.s corners are of two types \(FL double wishbone, FR multi-link\): a point cannot be mirrored from one to the other; move it on each corner \(FL\.N4, FR\.N4\)$'
expect_exit 1 "$KS" -v "$T/mixed.lua" -e 'set front.N4 1330 664.5 690'
expect_err_match "$msg"
"$KS" -v "$T/mixed.lua" -s /dev/stdin <<'LUA' || fail "the model after a refused set front.N4"
local function copy(t) local c = {} for k, v in pairs(t) do c[k] = type(v) == "table" and copy(v) or v end return c end
local function same(a, b, where)
  for k, v in pairs(b) do
    if type(v) == "table" then same(a[k], v, where .. "." .. k)
    else assert(a[k] == v, string.format("%s.%s: %s, was %s", where, k, tostring(a[k]), tostring(v))) end
  end
end
local before = copy(kinestat.show("hardpoints").hardpoints)
local undo = kinestat.show("vehicle").undo
local ok, e = pcall(kinestat.set, "front.N4", { 1330, 664.5, 690 })
assert(not ok and e:find("corners are of two types (FL double wishbone, FR multi-link)", 1, true), tostring(e))
same(kinestat.show("hardpoints").hardpoints, before, "hardpoints")
assert(kinestat.show("vehicle").undo == undo, "an undo step was added")
-- each corner on its own: FL's upper ball joint, FR's link 1 outer end
kinestat.set("FL.N4", { 1330, 664.5, 690 })
local h = kinestat.show("hardpoints").hardpoints
assert(h.FL.N4[3] == 690 and h.FR.N4[1] == before.FR.N4[1] and h.FR.N4[3] == before.FR.N4[3], "set FL.N4 moved FR")
kinestat.set("FR.N4", { 1340, -680, 695 })
h = kinestat.show("hardpoints").hardpoints
assert(h.FR.N4[3] == 695 and h.FL.N4[3] == 690, "set FR.N4")
-- the rear axle, two multi-links: still mirrored
kinestat.set("rear.N4", { -1360, 680, 695 })
h = kinestat.show("hardpoints").hardpoints
assert(h.RL.N4[2] == 680 and h.RR.N4[2] == -680 and h.RL.N4[3] == 695 and h.RR.N4[3] == 695, "rear.N4 not mirrored")
LUA
finish
