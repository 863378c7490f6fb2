# import chrono FILE.json [axle=front|rear] [tyre_radius=MM] on the
# Chrono-format files of tests/data/chrono (our own numbers): each template
# replaces one axle (its figures: the MacPherson's ratio 0.9565 and K 27.448,
# the double wishbone's spring on the lower arm K 13.771; the multi-link's
# spring on its trailing link, K 4.5131 as the paper's rear with spring_on =
# "link" in a vehicle file), the record says per axle what was read, where the rate came from,
# how it was placed and what was not taken; undo restores the model exactly; a
# vehicle file brings both axles; batch conversion saves a vehicle file that
# loads back and analyses the same; bad files and bad words: one message
# naming the file and the key, exit 1, the model unchanged.
. tests/lib.sh
scratch import
D=tests/data/chrono
P=vehicles/zhou2020.lua
# a vehicle file's rear with its spring on the trailing link N12-N13, held to
# the body by the universal joint MultiLink.json gives
on_link() {
  sed 's/^  rear = multilink {$/  rear = multilink { spring_on = "link", spring_link = "N12", ujoint = { chassis = {-0.54, 0.84, 0}, link = {0, 0, 1} },/' "$1" > "$2"
  grep -q 'spring_link' "$2" || fail "$2 has no link spring"
}
on_link $P "$T/paper_link.lua"
on_link vehicles/macpherson.lua "$T/mac_link.lua"
# the checks' helpers: the JSON records of a file in $T, a number near another
cat > "$T/check.lua" <<'LUA'
local json = dofile("tests/json.lua")
local function lines(name)
  local r = {}
  for l in io.lines(os.getenv("T") .. "/" .. name) do r[#r + 1] = json.decode(l) end
  return r
end
local function near(a, b, t, what)
  assert(type(a) == "number" and math.abs(a - b) <= t, string.format("%s = %s, want %.6g", what, tostring(a), b))
end
return lines, near
LUA

# ---- templates into the paper's vehicle, and undo --------------------------
expect_exit 0 "$KSABS" -v $P --json -e 'show hardpoints' -e "import chrono $D/MacPhersonStrut.json axle=front" \
  -e 'analyze' -e 'undo' -e 'show hardpoints' -e "import chrono $D/DoubleWishbone.json axle=front tyre_radius=300" \
  -e 'analyze' -e "import chrono $D/MultiLink.json axle=rear" -e 'analyze' -e 'undo' -e 'undo' -e 'show hardpoints'
out > "$T/templates"
[ -s /tmp/ks_err.$$ ] && fail "messages on stderr: $(err)"
expect_exit 0 "$KSABS" -v vehicles/macpherson.lua --json -e 'analyze'
out > "$T/mac"
expect_exit 0 "$KSABS" -v "$T/paper_link.lua" --json -e "import chrono $D/DoubleWishbone.json axle=front tyre_radius=300" \
  -e 'analyze'
out | sed -n 2p > "$T/paper_link"
T=$T ks_lua <<'LUA' || fail "templates"
local lines, near = dofile(os.getenv("T") .. "/check.lua")
local r, mac, plink = lines("templates"), lines("mac")[1], lines("paper_link")[1]
assert(#r == 12, "12 records, got " .. #r)
local orig, imp, an, undone, back, dw, andw, ml, anml, u1, u2, last = table.unpack(r)
-- the MacPherson template: vehicles/macpherson.lua's front in the paper's vehicle
assert(imp.ok and imp.changed == "import chrono tests/data/chrono/MacPhersonStrut.json axle=front", "changed: " .. tostring(imp.changed))
local f = imp.axles.front
assert(imp.axles.rear == nil, "a template brings one axle")
assert(f.template == "MacPhersonStrut" and f.type == "macpherson" and f.spring_on == "carrier", "front: template and type")
assert(f.file == "tests/data/chrono/MacPhersonStrut.json" and f.name == "kinestat test MacPherson strut", "front: file and name")
assert(f.read:find('N3 "Spring"."Location Chassis"', 1, true) and f.read:find('N1 "Spring"."Location Upright"', 1, true), "read: " .. f.read)
near(f.rate, 30, 1e-9, "rate"); assert(f.rate_from == "Spring Curve Data", "rate from the curve: " .. f.rate_from)
assert(f.rate_note:find('the slope of "Spring Curve Data" at the design length 344.964 mm', 1, true), "rate note: " .. f.rate_note)
near(f.design_length, 344.9638, 5e-5, "design length"); near(f.free_length, 400, 0, "free length")
near(f.tyre_radius, 300, 0, "tyre radius")
assert(f.tyre_radius_from == "of the front axle replaced: FL's wheel_center above its contact point", "radius from: " .. f.tyre_radius_from)
near(f.offset[1], 1400, 1e-9, "offset x"); near(f.offset[3], 326, 1e-9, "offset z")
assert(f.placed:find("the wheel centre keeps the front axle's x (1360 mm), the contact points on the ground", 1, true), "placed: " .. f.placed)
assert(f.placed:find("strut_box is dropped", 1, true), "placed: the box dropped")
assert(f.approximations == "none", "approximations: " .. f.approximations)
for _, w in ipairs({ "masses (Spindle, Upright, Control Arm, Strut)", "inertias (", "dampers (Shock)", "sizes for drawing" }) do
  assert(f.not_taken:find(w, 1, true), "not taken: " .. w .. " in " .. f.not_taken)
end
for _, c in ipairs({ "FL", "FR" }) do
  near(an.corners[c].motion_ratio, 0.9565, 5e-5, c .. " ratio"); near(an.corners[c].K, 27.448, 5e-4, c .. " K")
  near(an.corners[c].K, mac.corners[c].K, 1e-9, c .. " K as vehicles/macpherson.lua's")
  for i = 1, 6 do near(an.corners[c].SH[i], mac.corners[c].SH[i], 1e-7, c .. " S_H as vehicles/macpherson.lua's") end
end
near(an.corners.RL.K, 21.210, 5e-4, "the rear stays the paper's")
-- undo restores the hardpoints exactly
assert(undone.undone == imp.changed, "undo names the import")
local function same(a, b, path)
  if type(a) ~= "table" then assert(a == b, path .. ": " .. tostring(a) .. " ~= " .. tostring(b)); return end
  for k, v in pairs(a) do same(v, b[k], path .. "." .. k) end
  for k in pairs(b) do assert(a[k] ~= nil, path .. "." .. k .. " appeared") end
end
same(back, orig, "after undo")
-- the double wishbone: "Location Arm" is the lower arm (spring on the arm's 0.6775, 13.771), the rate from the coefficient
local d = dw.axles.front
assert(d.template == "DoubleWishbone" and d.spring_on == "lower_arm" and d.rate_from == "Spring Coefficient", "dw")
assert(d.rate_note == 'spring rate 30 N/mm from "Spring Coefficient" (30000 N/m)', "dw rate note: " .. d.rate_note)
assert(d.tyre_radius_from == "given" and dw.changed:find("tyre_radius=300", 1, true), "dw: the radius given")
assert(d.not_taken:find("bushings (Lower Control Arm)", 1, true), "dw: bushings not taken: " .. d.not_taken)
near(andw.corners.FL.motion_ratio, 0.6775, 5e-5, "dw ratio"); near(andw.corners.FL.K, 13.771, 5e-4, "dw K")
-- the multi-link at the rear: the paper's Table 3 with "Location Link" a point of the trailing link,
-- nothing approximate: K 4.5131 and ratio 0.38786, the vehicle file's with spring_on = "link" (a
-- carrier point would give 0.8408 and 21.210)
local m = ml.axles.rear
assert(m.template == "MultiLink" and m.type == "multilink" and ml.axles.front == nil, "ml")
assert(m.spring_on == "link", "ml spring_on: " .. tostring(m.spring_on))
assert(m.approximations == "none", "ml approx: " .. m.approximations)
assert(m.read:find('the spring\'s link N12-N13 on its universal joint "Trailing Link"."Universal Joint Axis Chassis"', 1, true),
  "ml read: " .. m.read)
for _, c in ipairs({ "RL", "RR" }) do
  near(anml.corners[c].K, plink.corners[c].K, 1e-9, c .. " ml K as the link vehicle's")
  near(anml.corners[c].motion_ratio, plink.corners[c].motion_ratio, 1e-12, c .. " ml ratio as the link vehicle's")
  for i = 1, 6 do near(anml.corners[c].SH[i], plink.corners[c].SH[i], 1e-7, c .. " ml S_H as the link vehicle's") end
end
near(anml.corners.RL.K, 4.5131, 5e-5, "ml K"); near(anml.corners.RL.motion_ratio, 0.38786, 5e-6, "ml ratio")
near(anml.corners.FL.K, 13.771, 5e-4, "the front stays the imported double wishbone")
same(last, orig, "after two undos")
LUA

# ---- a vehicle file: both axles, vehicles/macpherson.lua again -------------
expect_exit 0 "$KSABS" --json -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=300" -e 'analyze 3' \
  -e 'corner 3' -e 'show vehicle'
out > "$T/veh"
expect_exit 0 "$KSABS" -v "$T/mac_link.lua" --json -e 'analyze 3' -e 'corner 3'
out > "$T/mac3"
T=$T ks_lua <<'LUA' || fail "vehicle file"
local lines, near = dofile(os.getenv("T") .. "/check.lua")
local imp, an, co, sv = table.unpack(lines("veh"))
local man, mco = table.unpack(lines("mac3"))
assert(imp.axles.front.template == "MacPhersonStrut" and imp.axles.rear.template == "MultiLink", "both axles")
assert(imp.vehicle == "kinestat test vehicle: MacPherson front, multi-link rear", "name: " .. imp.vehicle)
assert(imp.vehicle_note:find("mass 1000 kg and CG (100, 0, 700) mm of the chassis frame", 1, true), "note: " .. imp.vehicle_note)
assert(imp.vehicle_note:find("driveline and powertrain (Driveline)", 1, true), "the driveline not taken")
assert(imp.axles.front.placed:find('"Axles"[0] at its "Suspension Location"', 1, true), "front placed")
assert(sv.file == "tests/data/chrono/vehicle/Vehicle_MacPherson.json" and sv.mass == 1000, "show vehicle")
near(sv.cg[3], 900, 1e-9, "CG height")
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do near(an.corners[c].K, man.corners[c].K, 1e-9, c .. " K") end
near(co.roll_deg, mco.roll_deg, 1e-9, "roll as vehicles/macpherson.lua's with the rear spring on the link")
near(co.pitch_deg, mco.pitch_deg, 1e-9, "pitch as vehicles/macpherson.lua's with the rear spring on the link")
LUA

# ---- the MultiLink template placed is vehicles/macpherson.lua's rear again,
# its spring on the trailing link ---
# its "Upper Arm" is the layout's links N4-N5 and N6-N7 sharing the ball joint
# N4 = N6, its "Tierod" the steering link N8-N9 (which a rack moves and which
# defines the virtual kingpin): the same hardpoints, so the same geometry,
# travel and steering as the vehicle file's
M=vehicles/macpherson.lua
expect_exit 0 "$KSABS" -v $M --json -e 'show hardpoints'
out > "$T/ml_orig"
expect_exit 0 "$KSABS" -v $M --json -e "import chrono $D/MultiLink.json axle=rear" -e 'show hardpoints'
out | sed -n 2p > "$T/ml_imp"
T=$T ks_lua <<'LUA' || fail "the imported MultiLink's hardpoints are not vehicles/macpherson.lua's rear"
local lines, near = dofile(os.getenv("T") .. "/check.lua")
local a, b = lines("ml_orig")[1].hardpoints, lines("ml_imp")[1].hardpoints
for _, c in ipairs({ "RL", "RR" }) do
  assert(b[c].type == "multilink", c .. " type")
  for k, p in pairs(a[c]) do
    if type(p) == "table" then
      for j = 1, 3 do near(b[c][k][j], p[j], 1e-9, c .. "." .. k .. "[" .. j .. "]") end
    end
  end
end
LUA
for line in 'geometry rear' 'travel rear -30 30 15' 'steer curve -10 10 5 axle=rear' 'steer 4 axle=rear'; do
  expect_exit 0 "$KSABS" -v "$T/mac_link.lua" --json -e "$line"
  out > "$T/ml_want"
  expect_exit 0 "$KSABS" -v $M --json -e "import chrono $D/MultiLink.json axle=rear" -e "$line"
  out | tail -n 1 > "$T/ml_got"
  cmp -s "$T/ml_want" "$T/ml_got" || fail "$line after importing the MultiLink differs from vehicles/macpherson.lua's with the link spring: $(diff "$T/ml_want" "$T/ml_got" | head -6)"
done
# the figures of that rear: camber gain and roll centre at rest, the steer angle at +4 mm of rack
expect_exit 0 "$KSABS" -v $M -e "import chrono $D/MultiLink.json axle=rear" -e 'geometry RL'
expect_out_match '^ +camber gain +-0\.0134 +deg/mm$'
expect_exit 0 "$KSABS" -v $M -e "import chrono $D/MultiLink.json axle=rear" -e 'travel rear 0 0 1'
expect_out_match '^ +0\.0000 +0\.3879 +4\.5131 +92\.1647 +0\.0000$'
expect_exit 0 "$KSABS" -v $M -e "import chrono $D/MultiLink.json axle=rear" -e 'steer 4 axle=rear'
expect_out_match '^steer angle left +-1\.6423 +deg$'

# ---- batch conversion: import, save, load back, the same analysis ----------
expect_exit 0 "$KSABS" -v $P -e "import chrono $D/MacPhersonStrut.json axle=front tyre_radius=470" \
  -e "save $T/out.lua" -e 'analyze 3' -e 'corner 3 check'
out | sed '1,/^saved to /d' > "$T/converted"
expect_exit 0 "$KSABS" -v "$T/out.lua" -e 'analyze 3' -e 'corner 3 check'
out > "$T/reloaded"
cmp -s "$T/converted" "$T/reloaded" || fail "the saved conversion analyses differently: $(diff "$T/converted" "$T/reloaded" | head -5)"
grep -q 'front = macpherson {' "$T/out.lua" || fail "the saved file has no macpherson front"
expect_exit 0 "$KSABS" -v "$T/out.lua" --json -e 'show hardpoints'
out | grep -q '"FL":{"type":"macpherson",[^}]*"tyre_radius":470,"contact":\[1360,770,0\]' || fail "tyre radius 470: $(out | head -c 300)"
# a Chrono vehicle file with tyre_radius=, saved as a vehicle file (a template needs a vehicle to replace an axle of)
expect_exit 0 "$KSABS" -e "import chrono $D/vehicle/Vehicle_MacPherson.json tyre_radius=470" -e "save $T/veh.lua"
expect_exit 0 "$KSABS" -v "$T/veh.lua" -e 'analyze'
unwrap /tmp/ks_out.$$ | grep -Eq '^vehicle +kinestat test vehicle: MacPherson front, multi-link rear$' ||
  fail "the imported vehicle's name: $(grep -A1 '^vehicle' /tmp/ks_out.$$)"
expect_exit 1 "$KSABS" -e "import chrono $D/MacPhersonStrut.json axle=front tyre_radius=470" -e "save $T/none.lua"
expect_err_match "MacPhersonStrut.json: a suspension template replaces one axle of the vehicle: load a vehicle first"
[ -e "$T/none.lua" ] && fail "a refused import went on to save"

# ---- bad files: the file and the key named, exit 1, the model unchanged ----
refused() { # refused LINE REGEX: the line fails on the paper's vehicle with a message matching REGEX
  expect_exit 1 "$KSABS" -v $P -e "$1"
  expect_err_match "$2"
}
bad() { refused "import chrono $1 axle=front" "$2"; }
bad $D/bad_missing_location.json '^kinestat: tests/data/chrono/bad_missing_location\.json: front corners FL and FR: "Control Arm"\."Location Upright": missing \(the lower ball joint N8'
bad $D/bad_template.json "^kinestat: tests/data/chrono/bad_template\.json: \"Template\": 'SolidAxle' is not a suspension kinestat has a model for \(accepted: DoubleWishbone, MacPhersonStrut, MultiLink, SemiTrailingArm, ThreeLinkIRS\)"
bad $D/bad_not_json.json '^kinestat: tests/data/chrono/bad_not_json\.json:4:3: not JSON'
bad $D/bad_type.json '^kinestat: tests/data/chrono/bad_type\.json: front corners FL and FR: "Spring"\."Spring Coefficient": expected a number \(the spring rate in N/m\), got a string'
bad $D/no_such.json '^kinestat: tests/data/chrono/no_such\.json: cannot open the Chrono file: No such file or directory'
[ "$(err | wc -l)" = 1 ] || fail "more than one line of message: $(err)"
# bad words
refused "import chrono $D/MacPhersonStrut.json" 'MacPhersonStrut\.json: axle: say which axle the suspension template replaces \(axle=front or axle=rear\)'
refused "import chrono $D/MacPhersonStrut.json axle=middle" "import chrono: unknown axle 'middle' \(accepted: front, rear\)"
refused "import chrono $D/MacPhersonStrut.json axle=front tyre_radius=0" "import chrono: tyre_radius must be from 1 to 5000, not '0'"
refused "import chrono $D/vehicle/Vehicle_MacPherson.json" 'Vehicle_MacPherson\.json: tyre_radius: a Chrono vehicle file gives no tyre radius .*: give it as tyre_radius=MM'
refused "import chrono $D/vehicle/Vehicle_MacPherson.json axle=front tyre_radius=300" 'Vehicle_MacPherson\.json: axle: a vehicle file brings both axles'
refused "import adams $D/MacPhersonStrut.json" "import: unknown format 'adams' \(accepted: chrono\); usage: import chrono FILE\.json \[axle=front\|rear\] \[tyre_radius=MM\]"
# a front axle that states no tyre radius: the import says how to give one
sed -e '/wheel_center = /d' -e '/spindle = /d' $P > "$T/nowheel.lua"
expect_exit 1 "$KSABS" -v "$T/nowheel.lua" -e "import chrono $D/MacPhersonStrut.json axle=front"
expect_err_match 'MacPhersonStrut\.json: tyre_radius: a Chrono suspension file gives no tyre radius and the front axle it replaces states none .*give it as tyre_radius=MM'
expect_exit 0 "$KSABS" -v "$T/nowheel.lua" -e "import chrono $D/MacPhersonStrut.json axle=front tyre_radius=300"
# the geometry of a top mount on the strut's lower point: the file, the corner and the points
sed 's/"Location Chassis":         \[-0.08, 0.6, 0.434\]/"Location Chassis": [-0.05, 0.65, 0.094]/' $D/MacPhersonStrut.json > "$T/mount.json"
refused "import chrono $T/mount.json axle=front" "mount\.json: .*front corner FL.*top mount \(N3\) sits on the strut's lower point \(N1\)"
# the model is unchanged after each refusal (line mode goes on after a failed line)
printf '%s\n' 'show hardpoints' "import chrono $D/bad_type.json axle=front" "import chrono $D/bad_not_json.json axle=front" \
  "import chrono $D/bad_missing_location.json axle=front" "import chrono $D/bad_template.json axle=front" \
  "import chrono $T/mount.json axle=front" "import chrono $D/vehicle/Vehicle_MacPherson.json" 'show hardpoints' 'show vehicle' |
  "$KSABS" --json $P > "$T/lines" 2> "$T/lines.err"
[ "$(wc -l < "$T/lines")" = 3 ] || fail "line mode: $(wc -l < "$T/lines") records, want 3"
[ "$(sed -n 1p "$T/lines")" = "$(sed -n 2p "$T/lines")" ] || fail "a refused import changed the hardpoints"
sed -n 3p "$T/lines" | grep -q '"undo":0,' || fail "a refused import left an undo step: $(sed -n 3p "$T/lines")"
[ "$(wc -l < "$T/lines.err")" = 6 ] || fail "six refusals, one line each: $(cat "$T/lines.err")"

# ---- hostile files ---------------------------------------------------------
# a vehicle file by a relative name, from its own directory: its templates
# are found in the parent directories (past the working directory), and it
# corners as vehicles/macpherson.lua with its rear spring on the trailing link does (roll 3.8357 deg at
# AY 3; 2.7259 with the spring on the carrier)
(cd $D/vehicle && "$KSABS" -e 'import chrono Vehicle_MacPherson.json tyre_radius=300' -e 'corner 3') > "$T/rel" 2>&1 ||
  fail "a vehicle file by a relative name: $(tail -n 3 "$T/rel")"
expect_exit 0 "$KSABS" -v "$T/mac_link.lua" -e 'corner 3'
[ "$(grep '^roll' "$T/rel")" = "$(out | grep '^roll')" ] || fail "a vehicle file by a relative name: not the link vehicle's roll"
grep -Eq '^roll +3\.8357 +deg' "$T/rel" || fail "a vehicle file by a relative name: not the roll 3.8357: $(grep '^roll' "$T/rel")"
grep -q '^    file  *\.\./\.\./chrono/MacPhersonStrut\.json$' "$T/rel" || fail "the front's template: $(grep 'file' "$T/rel")"
# a "Name" in Latin-1 (not UTF-8): taken with the byte as its escape, said on
# stderr; the saved file loads again with that name
cp -r $D "$T/chrono"
sed "s/\"Name\":     \"kinestat test vehicle: MacPherson front, multi-link rear\"/\"Name\": \"li$(printf '\262')k\"/" \
  $D/vehicle/Vehicle_MacPherson.json > "$T/chrono/vehicle/latin1.json"
expect_exit 0 "$KSABS" -e "import chrono $T/chrono/vehicle/latin1.json tyre_radius=300" -e "save $T/latin1.lua"
expect_err_match "^kinestat: warning: $T/chrono/vehicle/latin1\.json: \"Name\": byte 3 is not UTF-8 text: taken as 'li\\\\178k' \(each such byte as its decimal escape\)$"
expect_exit 0 "$KSABS" -v "$T/latin1.lua" -e 'show vehicle'
expect_out_match '^vehicle +li\\178k$'
# a key given twice: refused, naming the key and both lines (Chrono takes the first)
sed 's/"Free Length":              0.4,/"Free Length": 0.4, "Free Length": 0.2,/' $D/MacPhersonStrut.json > "$T/dup.json"
refused "import chrono $T/dup.json axle=front" "^kinestat: $T/dup\.json:60:25: \"Spring\"\.\"Free Length\": the key is given twice in its object \(first at line 60\): Chrono reads the first, other JSON readers the last; give it once$"

# ---- the Lua API and help ----------------------------------------------------
"$KSABS" -v $P -s /dev/stdin <<'LUA' || fail "kinestat.import"
local r = kinestat.import("chrono", "tests/data/chrono/MacPhersonStrut.json", { axle = "front", tyre_radius = 300 })
assert(r.axles.front.rate == 30 and r.axles.front.rate_from == "Spring Curve Data")
assert(math.abs(kinestat.show("corners").corners.FL.K - 27.448) < 5e-4)
local v = kinestat.load("vehicles/zhou2020.lua")
v:import("chrono", "tests/data/chrono/MultiLink.json", { axle = "rear" })
assert(v:show("hardpoints").hardpoints.RL.type == "multilink")
assert(kinestat.show("hardpoints").hardpoints.RL.type == "multilink" and kinestat.show("hardpoints").hardpoints.FL.type == "macpherson")
local ok, msg = pcall(kinestat.import, "chrono", "tests/data/chrono/bad_type.json", { axle = "rear" })
assert(not ok and msg:find('bad_type.json: rear corners RL and RR: "Spring"."Spring Coefficient"', 1, true), tostring(msg))
assert(kinestat.show("hardpoints").hardpoints.RL.spring == 30)
LUA
expect_exit 0 "$KSABS" -e 'help import'
expect_out_match '^usage +import chrono FILE\.json \[axle=front\|rear\]$'
finish
