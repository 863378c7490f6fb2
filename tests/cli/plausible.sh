# Plausibility: warnings (not errors) in the records of load,
# show vehicle, show corners, analyze and set, with the number at fault: a
# nearly singular linkage (the smallest singular value of the scaled
# constraint wrenches below 0.01), a negative motion ratio, coordinates and
# a CG height that look like metres, a hardpoint far outside the wheel.
. tests/lib.sh
scratch plaus
export KINESTAT_INIT=
# the paper's vehicle: no warning anywhere
expect_exit 0 "$KS" "$V" --json -e 'show vehicle' -e 'show corners' -e 'analyze 3'
grep -q '"warnings"' /tmp/ks_out.$$ && fail "the paper's vehicle has warnings: $(out)"
# the paper's vehicle in metres (every coordinate / 1000)
"$KS" -s /dev/stdin "$T" <<'LUA' || fail "could not write the test vehicles"
local dir = arg[1]
local text = assert(io.open("vehicles/zhou2020.lua")):read("a")
local function write(name, t) local f = assert(io.open(dir .. "/" .. name, "w")); f:write(t); f:close() end
-- every number of a coordinate table in metres, the boxes out, the wheels from the contact
local m = text:gsub("strut_box = %b{},", ""):gsub("wheel_center = %b{}, spindle = %b{},", "")
m = m:gsub("(N%d+ = ){([^}]*)}", function(k, v)
  return k .. "{" .. v:gsub("[-%d.]+", function(x) return tostring(tonumber(x) / 1000) end) .. "}" end)
m = m:gsub("contact = {([^}]*)}", function(v)
  return "contact = {" .. v:gsub("[-%d.]+", function(x) return tostring(tonumber(x) / 1000) end) .. "}" end)
m = m:gsub("cg   = {0, 0, 900}", "cg = {0, 0, 0.9}")
write("metres.lua", m)
-- the front strut upside down: its lower joint where the top mount was
write("negative.lua", (text:gsub("N1 = {1340, 650, 205}", "N1 = {1401.5, 420, 672}")
  :gsub("N3 = {1401.5, 420, 672}", "N3 = {1340, 650, 205}")))
-- a typing error: the rear N13 at x -10315 instead of -1031.5
write("far.lua", (text:gsub("N13 = {%-1031.5", "N13 = {-10315")))
LUA
expect_exit 0 "$KS" "$T/metres.lua" --json -e 'show vehicle'
expect_out_match '"every hardpoint coordinate is below 10 \(the largest 1\.509\): they look like metres, but kinestat takes millimetres"'
expect_out_match '"the CG height 0\.9 looks like metres, but kinestat takes millimetres"'
expect_out_match 'front corner FL: the linkage is nearly singular: the smallest singular value of its scaled constraint wrenches is 0\.000[0-9]+ \(below 0\.01\)'
# the load itself says so (a warning: status 0), as a table
expect_exit 0 "$KS" -e "load $T/metres.lua"
expect_out_match '^warnings$'
expect_out_match '^  - every hardpoint coordinate is below 10'
expect_exit 0 "$KS" "$T/negative.lua" --json -e 'show corners'
expect_out_match 'front corner FL: the motion ratio -0\.[0-9]+ is negative: the strut lengthens as the wheel rises'
grep -q 'front corner FR' /tmp/ks_out.$$ && fail "the mirrored FR says it again"
expect_exit 0 "$KS" "$T/far.lua" --json -e 'analyze 3'
expect_out_match 'rear corner RL: N13 lies 8977 mm from the wheel centre, far outside'
# a set that makes one says so in its record; the one that undoes it does not
expect_exit 0 "$KS" "$V" --json -e 'set FL.N52 dx=+2000' -e 'undo'
sed -n 1p /tmp/ks_out.$$ | grep -q '"warnings":\[' || fail "set FL.N52 dx=+2000: no warning in its record: $(out)"
sed -n 2p /tmp/ks_out.$$ | grep -q '"warnings"' && fail "undo: a warning"
finish
