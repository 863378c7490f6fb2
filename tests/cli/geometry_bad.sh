# Bad input of the wheel geometry through the commands: a spindle on the wheel centre,
# a spin axis more than 45 deg from Y, a kingpin axis nearly parallel to the
# ground, an unknown spring_on, a rack travel beyond closure (in the file and
# by steer), a travel range across the reach of a link: one message naming
# the file, the corner and the point or the travel; exit 1 in batch; the
# live model unchanged (a session goes on with the design geometry); never
# a NaN
. tests/lib.sh
d=build/tests/out/geometry_bad
mkdir -p $d
# bad NAME SED-SCRIPT: the paper's file with one change
bad() { sed "$2" $V > $d/$1.lua; }
bad spindle 's|spindle = {1360, 670, 300},|spindle = {1360, 770, 300},|'
bad spin_axis 's|spindle = {1360, 670, 300},|spindle = {1260, 700, 300},|'
bad kingpin 's|    N4 = {1330, 664.5, 687},|    N4 = {1000, 736.7, 210},|'
bad spring_on 's|spring_on = "carrier",|spring_on = "strut",|'
bad rack 's|spring_on = "carrier",|spring_on = "carrier", rack = 500,|'
# each: the message (file, the field's line, corner, point), exit 1, and geometry never runs on it
check() { # check NAME FIELD REGEX: the message names the line of FIELD (`FIELD =`)
  expect_exit 1 $KS -v $d/$1.lua -e 'geometry'
  expect_err_match "^kinestat: $d/$1\.lua:$(line_of $d/$1.lua "[ ,{]$2 ="): front corner FL: $3"
  [ "$(wc -l < /tmp/ks_err.$$)" = 1 ] || fail "$1: more than one message: $(cat /tmp/ks_err.$$)"
  [ -s /tmp/ks_out.$$ ] && fail "$1: geometry printed something for a file that failed"
}
check spindle spindle "spindle: it coincides with wheel_center, so the spin axis is undefined"
check spin_axis spindle "spindle: the spin axis spindle -> wheel_center is 55\.0 deg from the outboard Y axis \(at most 45"
check kingpin N4 "N4: the kingpin axis N8-N4 is 88\.7 deg from the vertical, nearly parallel to the ground \(at most 80 deg\)"
check spring_on spring_on "spring_on: 'strut' is not where a double_wishbone's strut can sit \(accepted: carrier, lower_arm, link\)"
check rack rack "rack travel 500 mm: beyond the linkage's reach, which ends at 229\.7 mm: link N6-N7 locks the linkage there"

# in a session: every bad file and a rack beyond closure fail, the model stays the paper's
{
  echo 'geometry'
  for f in spindle spin_axis kingpin spring_on rack; do echo "load $d/$f.lua"; done
  echo 'steer 300'
  echo 'steer -250 axle=rear'
  echo 'travel FL 400 500 10'
  echo 'travel FL 290 320 10'
  echo 'geometry'
  echo 'show vehicle'
} > $d/session.txt
"$KS" --json $V < $d/session.txt > $d/session.jsonl 2> $d/session.err
[ $? = 1 ] || fail "a session with failed lines exits 1"
[ "$(wc -l < $d/session.err)" = 8 ] || fail "one message per failed line: $(cat $d/session.err)"
grep -q "^kinestat: steer front +300 mm: front corner FL: rack travel 300 mm: beyond the linkage's reach, which ends at 229\.7 mm: link N6-N7 locks the linkage there$" $d/session.err ||
  fail "steer 300: $(cat $d/session.err)"
grep -q "^kinestat: steer rear -250 mm: rear corner R[LR]: rack travel -250 mm: beyond the linkage's reach" $d/session.err ||
  fail "steer -250 axle=rear: $(cat $d/session.err)"
grep -q "^kinestat: travel: FL wheel travel 400 mm (bump): beyond the linkage's reach" $d/session.err ||
  fail "travel 400: $(cat $d/session.err)"
ks_lua <<'LUA' || fail "the model after the failures"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/geometry_bad/session.jsonl") do r[#r + 1] = json.decode(l) end
assert(#r == 4, "four lines succeeded, got " .. #r)
local before, reach, after, veh = r[1], r[2], r[3], r[4]
-- the travel across the reach kept its rows and said where it stopped
assert(reach.stopped == true and #reach.rows == 2 and reach.stopped_at_mm == 310)
assert(reach.note:find("^FL wheel travel 310 mm %(bump%): beyond the linkage's reach, which ends at 300%.6 mm: " ..
  "front corner FL: link N8%-N92 locks the linkage there$"), reach.note)
-- the model is the paper's: nothing changed, nothing to undo
assert(veh.undo == 0 and veh.file == "vehicles/zhou2020.lua", veh.file)
local function same(a, b, path)
  if type(a) == "table" then for k, x in pairs(a) do same(x, b[k], path .. "." .. tostring(k)) end
  else assert(a == b, path) end
end
same(before, after, "geometry")
LUA
# never a NaN: no figure of geometry, steer or travel is one, on a wheel far from the design
# (null only where none is defined: the Ackermann straight ahead, the anti-traction of an axle not driven)
bad tilted 's|spindle = {1360, 670, 300},|spindle = {1300, 700, 290},|'
expect_exit 0 $KS -v $d/tilted.lua --json -e 'geometry' -e 'travel FL -60 60 10' -e 'steer curve -30 30 10' -e 'steer 20'
sed 's/"ackermann_pct":null//g; s/"anti_traction_pct":null//g' /tmp/ks_out.$$ | grep -Eqi 'null|nan|inf' && fail "a NaN in the geometry of a tilted wheel"
expect_exit 0 $KS -v $d/tilted.lua -e 'geometry' -e 'travel FL -60 60 10'
grep -Eq -- '(^| )-?(nan|inf)' /tmp/ks_out.$$ && fail "a NaN in the tables"
finish
