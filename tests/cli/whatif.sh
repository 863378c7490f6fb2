# What-if: set POINT dx= dy= dz= is the absolute set of the moved
# point (on an axle both sides, mirrored); baseline + a move + compare shows
# the change of K and roll (the paper's front strut top mount N3 28 mm up:
# K FL 22.1871 -> 22.7209 N/mm, roll at 3 m/s^2 3.0526 -> 3.0151 deg); the
# model knows when it differs from its file; save over a hand-written file
# keeps its comments and rewrites only the changed numbers, or refuses
# without force and leaves file and model alone.
. tests/lib.sh
scratch whatif
export KINESTAT_INIT=
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "relative moves"
local function hp() return kinestat.show("hardpoints").hardpoints end
local function same(a, b, what) for i = 1, 3 do assert(a[i] == b[i], what .. ": " .. a[i] .. " vs " .. b[i]) end end
-- a corner: FL.N1 dy=+10 is FL.N1 at (1340, 660, 205), the others untouched
kinestat.set("FL.N1", { dy = 10 })
same(hp().FL.N1, {1340, 660, 205}, "FL.N1 dy=+10")
same(hp().FR.N1, {1340, -650, 205}, "FR.N1 after FL.N1 dy=+10")
local rel = kinestat.show("corners").corners.FL.K
kinestat.undo()
kinestat.set("FL.N1", {1340, 660, 205})
assert(kinestat.show("corners").corners.FL.K == rel, "the relative and the absolute set differ in K")
kinestat.undo()
-- an axle: front.N3 dz=+28 dy=-5 moves FL and FR, FR mirrored (y -> -y)
kinestat.set("front.N3", "dz=+28", "dy=-5")
same(hp().FL.N3, {1401.5, 415, 700}, "front.N3 FL")
same(hp().FR.N3, {1401.5, -415, 700}, "front.N3 FR")
local r = kinestat.show("corners").corners
assert(r.FL.K == r.FR.K, "the mirror differs")
kinestat.undo()
same(hp().FR.N3, {1401.5, -420, 672}, "undo")
-- the model knows it differs from its file
assert(kinestat.show("vehicle").modified == false, "modified after load")
kinestat.set("front.N3", { dz = 28 })
assert(kinestat.show("vehicle").modified == true, "not modified after set")
kinestat.undo()
assert(kinestat.show("vehicle").modified == false, "modified after undo back to the file")
-- baseline, the move, compare
assert(not pcall(kinestat.compare), "compare without a baseline")
kinestat.baseline()
kinestat.set("front.N3", { dz = 28 })
local c = kinestat.compare()
local function near(x, y, e) return math.abs(x - y) < e end
assert(near(c.results.K_FL.baseline, 22.1871, 5e-5) and near(c.results.K_FL.now, 22.7209, 5e-5), "K FL")
assert(near(c.results.K_FL.change, 0.5338, 5e-5), "K FL change " .. c.results.K_FL.change)
assert(near(c.results.roll.baseline, 3.0526, 5e-5) and near(c.results.roll.now, 3.0151, 5e-5), "roll")
assert(near(c.results.roll.change, -0.0375, 5e-5), "roll change " .. c.results.roll.change)
assert(c.results.K_RL.change == 0, "K RL changed")
assert(c.changed["FL.N3"][3] == 28 and c.changed["FR.N3"][3] == 28 and c.changed["FL.N1"] == nil, "changed")
LUA
# the table of compare: a row a result, at most 80 columns
expect_exit 0 "$KS" "$V" -e baseline -e 'set front.N3 dz=+28' -e compare
expect_out_match '^K, wheel rate FL +22\.1871 +22\.7209 +0\.5338 +N/mm$'
expect_out_match '^roll at AY \(equilibrium\) +3\.0526 +3\.0151 +-0\.0375 +deg$'
expect_out_match '^  FL\.N3 +0\.0000 +0\.0000 +28\.0000 +mm$'
awk 'length($0) > 80 { bad = 1 } END { exit bad }' /tmp/ks_out.$$ || fail "compare: a line wider than 80 columns"
# compare changed: only what the move changed (the top mount moves K, the
# roll and its split, the wheel loads, the front ride frequencies, every
# corner's spring and link forces at AY; no wheel geometry, nothing of the
# rear's own), the others counted
expect_exit 0 "$KS" "$V" -e baseline -e 'set front.N3 dz=+28' -e 'compare changed'
expect_out_match '^K, wheel rate FL +22\.1871 +22\.7209 +0\.5338 +N/mm$'
expect_out_match '^roll stiffness, front +459\.1859 +470\.2343 +11\.0484 +N m/deg$'
expect_out_match '^results the same \(not listed\) +49$'
out | grep -Eq '^(K, wheel rate RL|caster FL|roll stiffness, rear|roll-centre height) ' && fail "compare changed lists an unchanged result: $(out)"
# nothing changed: an empty list, said so; an AY where the equilibrium
# cannot be solved: those results are listed as unknown, not counted the same
expect_exit 0 "$KS" "$V" -e baseline -e 'compare changed'
expect_out_match '^result +none$'
expect_out_match '^results the same \(not listed\) +82$'
expect_exit 0 "$KS" "$V" -e baseline -e 'set front.N3 dz=+28' -e 'compare 30 changed'
expect_out_match '^roll at AY \(equilibrium\) +unknown +unknown +unknown$'
expect_out_match '^results the same \(not listed\) +49$'
expect_exit 0 "$KS" "$V" --json -e baseline -e 'set front.N3 dz=+28' -e 'compare changed'
out | tail -1 > "$T/changed.json"
"$KS" -s /dev/stdin "$T/changed.json" <<'LUA' || fail "compare changed in JSON"
local c = dofile("tests/json.lua").decode(assert(io.open(arg[1])):read("a"))
local n = 0
for k, r in pairs(c.results) do
  n = n + 1
  assert(r.change ~= 0, k .. " listed with no change")
end
-- (27 at AY and at rest, and the 6 of braking at the default AX = -5 m/s^2)
assert(n == 33 and c.unchanged == 49, string.format("%d listed, %s the same", n, tostring(c.unchanged)))
assert(c.results.K_RL == nil and c.results.caster_FL == nil and c.results.wheel_load_FL.change < 0 and
  c.results.spring_force_RL.change ~= 0, "which are listed")
LUA
# save over a hand-written file: its comments stay, the changed numbers change
cp "$V" "$T/car.lua"
expect_exit 0 "$KS" "$T/car.lua" -e 'set front.N3 dz=+28' -e 'spring rear 25' -e "save $T/car.lua"
expect_out_match '^numbers rewritten in place \(comments kept\) +2$'
grep -c '^ *--' "$V" > "$T/want"; grep -c '^ *--' "$T/car.lua" > "$T/got"
cmp -s "$T/want" "$T/got" || fail "the comment lines did not survive the save: $(cat "$T/got") of $(cat "$T/want")"
diff "$V" "$T/car.lua" | grep '^[<>]' > "$T/diff"
[ "$(wc -l < "$T/diff")" = 4 ] || fail "save rewrote more than two lines: $(cat "$T/diff")"
grep -q '^>     N3 = {1401.5, 420, 700}, *-- strut, upper joint (body)$' "$T/diff" || fail "N3 not rewritten in place: $(cat "$T/diff")"
grep -q '^>     contact = {-1340, 760, 0}, spring = 25,$' "$T/diff" || fail "the rear spring not rewritten: $(cat "$T/diff")"
expect_exit 0 "$KS" "$T/car.lua" --json -e 'show corners'
expect_out_match '"FL":\{[^}]*"K":22\.7208'
# a change the file has no place for (a rate it computes): refused, file and model unchanged
sed 's/^\(    contact = {-1340, 760, 0}, spring = \)30,$/\115 * 2,/' "$V" > "$T/car.lua"
cp "$T/car.lua" "$T/car0.lua"
grep -q 'spring = 15 \* 2,$' "$T/car.lua" || fail "the rear spring was not made an expression"
expect_exit 1 "$KS" "$T/car.lua" -e 'spring rear 25' -e "save $T/car.lua"
expect_err_match "save: .*car\.lua is a vehicle file written by hand .* the file with its numbers rewritten would not load to the model exactly; save .*car\.lua force rewrites it"
cmp -s "$T/car0.lua" "$T/car.lua" || fail "the refused save changed the file"
expect_exit 0 "$KS" "$T/car.lua" -e 'spring rear 25' -e "save $T/car.lua force"
head -1 "$T/car.lua" | grep -q '^-- kinestat vehicle file (written by kinestat save)$' || fail "force: not written anew"
# a file that is no vehicle file is not ours to replace without force
echo 'my notes' > "$T/notes.txt"
expect_exit 1 "$KS" "$V" -e "save $T/notes.txt"
expect_err_match "save: .*notes\.txt was not written by kinestat and is no vehicle file"
[ "$(cat "$T/notes.txt")" = "my notes" ] || fail "the notes were overwritten"
# one that save wrote is written anew without a word
expect_exit 0 "$KS" "$V" -e "save $T/mine.lua" -e 'set front.N3 dz=+1' -e "save $T/mine.lua"
finish
