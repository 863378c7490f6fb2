# travel: wheel geometry against wheel travel, exact closure at every step:
# the rows' keys and figures, bump and roll, the reach of the linkage (rows
# kept, a note naming the travel and the link), the model left alone
. tests/lib.sh
expect_exit 0 $KS -v $V --json -e 'travel FL -80 80 10' -e 'travel front -20 20 20 mode=roll' -e 'geometry' \
  -e 'travel FL 250 400 50' -e 'show vehicle'
out > build/tests/out/travel.jsonl
ks_lua <<'LUA' || fail "travel JSON"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/travel.jsonl") do r[#r + 1] = json.decode(l) end
local bump, roll, g, reach, veh = r[1], r[2], r[3], r[4], r[5]
local function near(got, want, tol, what)
  assert(type(got) == "number" and math.abs(got - want) <= tol, string.format("%s = %s, want %.6g", what, tostring(got), want))
end
assert(bump.chart == "travel" and bump.corner == "FL" and bump.axle == "front" and bump.mode == "bump")
assert(#bump.rows == 17 and bump.nrows == 17 and bump.stopped == false, "17 rows from -80 to 80")
-- the keys of every row
for _, row in ipairs(bump.rows) do
  for _, k in ipairs({ "travel_mm", "camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_mm", "trail_mm",
      "kingpin_offset_mm", "motion_ratio", "K_N_per_mm", "roll_centre_height_mm", "track_change_mm" }) do
    assert(type(row[k]) == "number", "row key " .. k)
  end
end
-- the row at 0 is the design position: geometry's figures
local z, FL = bump.rows[9], g.corners.FL
assert(z.travel_mm == 0)
for _, k in ipairs({ "camber_deg", "toe_deg", "caster_deg", "kpi_deg", "scrub_mm", "trail_mm", "kingpin_offset_mm",
    "motion_ratio", "K_N_per_mm" }) do near(z[k], FL[k], 1e-9, "travel 0: " .. k) end
assert(z.K == nil and FL.K == nil, "K's key names its unit, N/mm")
near(z.motion_ratio, 0.8600, 5e-5, "travel 0: motion ratio 0.8600"); near(z.K_N_per_mm, 22.187, 5e-4, "travel 0: K 22.187")
-- away from the design position r_H passes through the lowest point of the wheel circle: the
-- paper's front-left at -40 and +40 mm (the design contact point carried along gives 0.8468, 0.8781)
assert(bump.rows[5].travel_mm == -40 and bump.rows[13].travel_mm == 40)
near(bump.rows[5].motion_ratio, 0.8464, 5e-5, "motion ratio at -40 mm"); near(bump.rows[13].motion_ratio, 0.8784, 5e-5, "motion ratio at +40 mm")
near(bump.rows[5].K_N_per_mm, 30 * bump.rows[5].motion_ratio ^ 2, 1e-9, "K = ks ratio^2 at -40 mm")
near(z.roll_centre_height_mm, 50.16, 5e-3, "travel 0: front roll centre 50.16 mm")
near(z.track_change_mm, 0, 1e-9, "travel 0: no track change")
-- bump: the wheel at 80 mm of bump, the exact closure's figures (both wheels alike, the body level)
local b80 = bump.rows[17]
assert(b80.travel_mm == 80 and b80.other_travel_mm == 80 and math.abs(b80.body_roll_deg) < 1e-9)
near(b80.camber_deg, -1.4706, 5e-5, "camber at 80 mm bump"); near(b80.toe_deg, -0.1572, 5e-5, "toe at 80 mm bump")
near(b80.roll_centre_height_mm, -69.2116, 5e-4, "roll centre at 80 mm bump")
near(b80.other_camber_deg, b80.camber_deg, 1e-9, "a symmetric axle in bump: the right wheel as the left")
near(bump.rows[1].camber_deg, 0.4030, 5e-5, "camber at 80 mm rebound")
-- roll: the other wheel by minus the travel; the roll centre moves sideways, the same height both ways
assert(roll.mode == "roll" and #roll.rows == 3)
local lo, hi = roll.rows[1], roll.rows[3]
assert(lo.other_travel_mm == 20 and hi.other_travel_mm == -20)
near(lo.roll_centre_height_mm, hi.roll_centre_height_mm, 1e-9, "roll: the same roll-centre height either way")
near(lo.roll_centre_lateral_mm, -hi.roll_centre_lateral_mm, 1e-9, "roll: the roll centre mirrored")
assert(math.abs(hi.roll_centre_lateral_mm) > 10, "roll: the roll centre moves off the centreline")
near(lo.body_roll_deg, -hi.body_roll_deg, 1e-9, "roll: the body rolls either way alike")
near(hi.other_camber_deg, lo.camber_deg, 1e-9, "roll: the right wheel at -20 is the left at -20")
-- the reach: rows up to 300 mm kept, then a note naming the travel and the link
assert(reach.stopped == true and reach.nrows == 2 and #reach.rows == 2 and reach.stopped_at_mm == 350, reach.nrows)
assert(reach.rows[2].travel_mm == 300)
assert(reach.note == "FL wheel travel 350 mm (bump): beyond the linkage's reach, which ends at 300.6 mm: front corner FL: " ..
  "link N8-N92 locks the linkage there", reach.note)
-- the model is left alone
assert(veh.undo == 0, "travel changes nothing")
LUA
# the table: rows in blocks within 80 columns, the abscissa in each
expect_exit 0 $KS -v $V -e 'travel FL -80 80 40'
expect_out_match '^ +travel_mm +camber_deg +toe_deg +caster_deg +kpi_deg +scrub_mm +trail_mm$'
expect_out_match '^ +travel_mm motion_ratio K_N_per_mm roll_centre_height_mm roll_centre_lateral_mm$'
expect_out_match '^ +-40\.0000 +0\.8464 +21\.4930 '
expect_out_match '^ +80\.0000 +-1\.4706 +-0\.1572 '
[ "$(grep -c 'travel_mm' /tmp/ks_out.$$)" -ge 4 ] || fail "travel: the rows are not in blocks"
awk 'length($0) > 80 { exit 1 }' /tmp/ks_out.$$ || fail "travel: a line wider than 80 columns"
# a travel the linkage cannot reach at all fails, naming the travel and the link; exit 1
expect_exit 1 $KS -v $V -e 'travel FL 400 500 50'
expect_err_match "^kinestat: travel: FL wheel travel 400 mm \(bump\): beyond the linkage's reach, which ends at 300\.6 mm: front corner FL: link N8-N92"
# however far beyond the reach: a travel whose count of 2 mm steps is more
# than an int holds (5e9) is refused as 1e9 is, not answered with the rest
# position; so is a rack travel as far
far() {
  expect_exit 1 $KS -v $V -e "travel front $1 $1 1"
  expect_err_match "^kinestat: travel: FL wheel travel $2 mm \\(bump\\): beyond the linkage's reach, which ends at $3 mm: front corner FL: link $4 locks"
}
far 1e10 '1e\+10' '300\.6' N8-N92
far -1e10 '-1e\+10' '-229\.4' N4-N51
far 1e300 '1e\+300' '300\.6' N8-N92
# rows before it are kept, and the note says where the reach ends
expect_exit 0 $KS -v $V -e 'travel FL 0 1e10 1e10'
expect_out_match '^stopped before TO +yes$'
expect_out_match '^stopped at +10000000000 +mm$'
expect_out_match '^note +FL wheel travel 1e\+10 mm \(bump\): beyond the$'
expect_exit 1 $KS -v $V -e 'steer curve 1e10 1e10 1'
expect_err_match "^kinestat: steer curve: front rack travel 1e\+10 mm: beyond the linkage's reach, which ends at 229\.7 mm: front corner FL: link N6-N7 locks"
# the reach in the table: the note, wrapped
expect_exit 0 $KS -v $V -e 'travel FL 250 400 50'
expect_out_match '^stopped before TO +yes$'
expect_out_match '^note +FL wheel travel 350 mm \(bump\): beyond the$'
# the roll centre two ways (man/guide/macpherson.md): at +40 mm of bump of
# vehicles/macpherson.lua's front, 41.354 mm below the ground the wheels
# stand on (a rig's pads, raised with the wheels) and 1.34 mm below the
# design ground, the body's own frame; at rest the two are the same
expect_exit 0 $KS -v vehicles/macpherson.lua --json -e 'travel front 0 40 40' -e 'travel front -40 40 40 mode=roll'
T=/tmp/ks_out.$$ ks_lua <<'LUA' || fail "travel: the roll centre in the body frame"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T")) do r[#r + 1] = json.decode(l) end
local rest, b40 = r[1].rows[1], r[1].rows[2]
assert(math.abs(b40.roll_centre_height_mm - -41.354) < 5e-4, "roll_centre_height_mm " .. b40.roll_centre_height_mm)
assert(math.abs(b40.roll_centre_body_mm - -1.343) < 5e-4, "roll_centre_body_mm " .. b40.roll_centre_body_mm)
assert(math.abs(rest.roll_centre_body_mm - 64.32) < 5e-3 and math.abs(rest.roll_centre_body_mm - rest.roll_centre_height_mm) < 1e-9,
  "at rest: 64.32 mm both ways")
for _, row in ipairs(r[2].rows) do assert(type(row.roll_centre_body_mm) == "number", "roll mode: a number") end
LUA
expect_exit 0 $KS -v vehicles/macpherson.lua -e 'travel front 40 40 1'
expect_out_match '^ +40\.0000 +0\.0000 +-1\.3434 '
# bad words: the grammar's messages
bad() { expect_exit 1 $KS -v $V -e "$1"; expect_err_match "$2"; }
bad 'travel FL -10 10 1 mode=twist' "travel: unknown mode 'twist' \(accepted: bump, roll\)"
bad 'travel FX -10 10 1' "unknown axle or corner 'FX'"
bad 'travel FL -10 10 -1' 'STEP -1 goes away from -10 to 10'
bad 'travel FL -10 10 0' 'travel: STEP must not be zero'
bad 'plot travel FL 400 500 10' "^kinestat: plot travel: FL wheel travel 400 mm \(bump\): beyond the linkage's reach"
# never a NaN: every figure of every row is a number (the JSON writes a NaN as null)
expect_exit 0 $KS -v $V --json -e 'travel RL -60 60 5' -e 'travel RR -30 30 10 mode=roll'
grep -Eqi 'null|nan|inf' /tmp/ks_out.$$ && fail "travel: a NaN or an infinity in the JSON"
finish
