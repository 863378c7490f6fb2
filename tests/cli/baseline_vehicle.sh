# A pinned baseline is of one vehicle: loading or importing another (another
# file, a whole Chrono vehicle) clears it, and the record says so (in batch
# and in Lua no one can be asked; the dashboard asks, tests/pty/baseline_vehicle.sh);
# the same file loaded again (after an edit, by another path, the file saved
# to) keeps it, and so does a Chrono template that replaces one axle (a
# design change of the same car), and a load that fails. Figures: the
# paper's K FL 22.1871 N/mm, and 22.7209 with N3 28 mm higher (compare's,
# man/guide/whatif.md).
. tests/lib.sh
scratch baseline_vehicle
D=tests/data/chrono
# the output with a text's continuation rows (from column 34) joined to its first
joined() { awk 'NR > 1 && substr($0, 1, 33) ~ /^ *$/ && substr($0, 34, 1) ~ /[^ ]/ { sub(/^ +/, ""); prev = prev " " $0; next }
  NR > 1 { print prev } { prev = $0 } END { print prev }' /tmp/ks_out.$$; }
# another file: cleared, said so; compare has no baseline
expect_exit 1 "$KS" -v "$V" -e baseline -e 'load vehicles/macpherson.lua' -e compare
joined | grep -qx 'baseline                         cleared: it was as loaded from vehicles/zhou2020\.lua, another vehicle'"'"'s design (baseline pins this one'"'"'s; undo brings it back)' ||
  fail "load of another file: $(joined | grep '^baseline ')"
expect_err_match '^kinestat: compare: no baseline yet'
# undo of that load pins the baseline again (compare: the paper's K FL
# 22.1871 both sides, a change made after it measured against it); redo
# clears it again; one pinned or cleared by hand is not brought back
V=$V ks_lua <<'LUA' || fail "the baseline a load cleared, back with its undo"
local live = kinestat.vehicle()
live:load(os.getenv("V"))
kinestat.baseline()
local r = live:load("vehicles/macpherson.lua")
assert(r.baseline:match("^cleared: .*undo brings it back%)$"), r.baseline)
r = kinestat.undo()
assert(r.baseline == "pinned again (as loaded from " .. os.getenv("V") .. "): the load that cleared it undone", tostring(r.baseline))
r = kinestat.redo() -- the load again
assert(r.baseline:match("^cleared again: it was as loaded from "), tostring(r.baseline))
assert(not pcall(kinestat.compare), "compare after redo of the load")
r = kinestat.undo()
assert(r.baseline:match("^pinned again "), tostring(r.baseline))
live:set("front.N3", { dz = 28 })
local c = kinestat.compare()
assert(string.format("%.4f %.4f", c.results.K_FL.baseline, c.results.K_FL.now) == "22.1871 22.7209",
  c.results.K_FL.baseline .. " " .. c.results.K_FL.now)
r = kinestat.undo() -- the set: the baseline stays as it is
assert(not kinestat.has(r, "baseline") and kinestat.compare().baseline:match("^as loaded from "), "undo of a set")
-- another baseline pinned by hand after the load: the load's undo keeps it
live:load("vehicles/macpherson.lua")
kinestat.baseline()
r = kinestat.undo()
assert(not kinestat.has(r, "baseline"), "a baseline pinned by hand replaced by the old one")
assert(kinestat.compare().baseline:match("^after load vehicles/macpherson"), kinestat.compare().baseline)
LUA
# no baseline pinned: the load says nothing of one
expect_exit 0 "$KS" -v "$V" -e 'load vehicles/macpherson.lua'
out | grep -q '^baseline' && fail "a load without a baseline speaks of one: $(out | grep '^baseline')"
# the same file edited and loaded again: kept, and compare shows the edit
cp "$V" "$T/v.lua"
ks_lua "$T/v.lua" <<'LUA' || fail "the same file loaded again"
local v = arg[1]
local live = kinestat.vehicle()
live:load(v)
kinestat.baseline()
local f = assert(io.open(v)); local text = f:read("a"); f:close()
local edited, n = text:gsub("N3 = {1401%.5, 420, 672}", "N3 = {1401.5, 420, 700}")
assert(n == 1, "the front N3 not found in the file")
f = assert(io.open(v, "w")); f:write(edited); f:close()
local r = live:load(v)
assert(r.baseline == "kept (as loaded from " .. v .. "): the file it was pinned on loaded again", tostring(r.baseline))
local c = kinestat.compare()
assert(string.format("%.4f %.4f", c.results.K_FL.baseline, c.results.K_FL.now) == "22.1871 22.7209",
  c.results.K_FL.baseline .. " " .. c.results.K_FL.now)
-- by another path: the same file
local dir, base = v:match("^(.*)/([^/]*)$")
r = live:load(dir .. "/./" .. base)
assert(r.baseline:match("^kept "), r.baseline)
-- another vehicle: cleared, and compare has none
r = live:load("vehicles/macpherson.lua")
assert(r.baseline:match("^cleared: it was as loaded from "), r.baseline)
assert(not pcall(kinestat.compare), "compare after the baseline was cleared")
-- the file the model was saved to: the live model's file
live:load(v)
kinestat.baseline()
live:set("front.N3", { dz = 28 })
live:save(dir .. "/saved.lua")
r = live:load(dir .. "/saved.lua")
assert(r.baseline:match("^kept %(after load .*/v%.lua%): the live model's file loaded again$"), r.baseline)
-- a load that fails leaves it pinned
assert(not pcall(live.load, live, dir .. "/missing.lua"), "a missing file loaded")
assert(kinestat.compare().baseline:match("^after load "), "the baseline after a failed load")
LUA
# a Chrono vehicle file: another vehicle, cleared
expect_exit 1 "$KS" -v "$V" -e baseline -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=300" -e compare
joined | grep -q '^baseline  *cleared: it was as loaded from vehicles/zhou2020\.lua, another vehicle' ||
  fail "the import of a vehicle: $(joined | grep '^baseline')"
expect_err_match '^kinestat: compare: no baseline yet'
# the same Chrono vehicle file imported again keeps it
expect_exit 0 "$KS" -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=300" -e baseline \
  -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=300" -e 'compare changed'
joined | grep -q '^baseline  *kept (as loaded from tests/data/chrono/vehicle/Vehicle_MacPherson\.json): the file it was pinned on loaded again$' ||
  fail "the same vehicle file imported again: $(joined | grep '^baseline ')"
# a template for one axle: a design change, kept (and not spoken of)
expect_exit 0 "$KS" -v "$V" -e baseline -e "import chrono $D/MacPhersonStrut.json axle=front" -e 'compare changed'
out | grep -q '^baseline  *\(kept\|cleared\)' && fail "the import of an axle speaks of the baseline"
expect_out_match '^K, wheel rate FL +22\.1871 '
# in the JSON, the record's baseline
expect_exit 0 "$KS" -v "$V" --json -e baseline -e 'load vehicles/macpherson.lua'
out | tail -1 | grep -q '"baseline":"cleared: it was as loaded from vehicles/zhou2020.lua, ' || fail "the JSON: $(out | tail -1)"
finish
