# The vehicle file's load setup: brake_bias (the front share of the braking
# force), drive and drive_front (the driven axles, the front share of the
# traction), brakes = { front = ..., rear = ... } (outboard or inboard) and
# gravity.  Each field is read and shown by show vehicle, a field left out is
# shown as its default; every bad value is refused naming the file, the line
# and the field, with the live model unchanged; save writes each field given
# (and only those) so that the file loads back to the same vehicle, bit for
# bit; save over a hand-written file rewrites them in place.
. tests/lib.sh
scratch vehicle_driveline
d=$T
# mk NAME LINES: the paper's vehicle with LINES (\n between them) after its mass
mk() { awk -v add="$2" '{ print } /^  mass = 1000,/ { print add }' "$V" > "$d/$1.lua"; }
# shows FILE KEY=VALUE...: the JSON of show vehicle on FILE holds each key
# (a dotted path) at exactly that value (a Lua literal), and defaults lists
# exactly the keys given after DEFAULTS
shows() {
  f=$1; shift
  expect_exit 0 "$KS" -v "$f" --json -e 'show vehicle'
  out > "$d/show.json"
  ks_lua "$d/show.json" "$@" <<'LUA' || fail "show vehicle of $f: $(head -c 600 "$d/show.json")"
local json = dofile("tests/json.lua")
local r = json.decode(io.lines(arg[1])())
local want_defaults, in_defaults = {}, false
for i = 2, #arg do
  if arg[i] == "DEFAULTS" then
    in_defaults = true
  elseif in_defaults then
    want_defaults[#want_defaults + 1] = arg[i]
  else
    local path, lit = arg[i]:match("^([%w_.]+)=(.*)$")
    local want = load("return " .. lit)()
    local v = r
    for k in path:gmatch("[^.]+") do v = v[k] end
    assert(v == want, string.format("%s is %s, want %s", path, tostring(v), tostring(want)))
  end
end
assert(#r.defaults == #want_defaults, "defaults: " .. table.concat(r.defaults, ", "))
for i, k in ipairs(want_defaults) do
  assert(r.defaults[i] == k, "defaults: " .. table.concat(r.defaults, ", ") .. ", want " .. table.concat(want_defaults, ", "))
end
LUA
}

# ---- the defaults: the paper's vehicle gives none of the fields ----
for k in brake_bias drive drive_front brakes gravity; do
  grep -q "^ *$k *=" "$V" && fail "the paper's vehicle gives $k: the defaults are not tested"
done
shows "$V" brake_bias=0.6 'drive="rear"' drive_front=0 'brakes.front="outboard"' 'brakes.rear="outboard"' \
  gravity=false DEFAULTS brake_bias drive brakes.front brakes.rear gravity
expect_exit 0 "$KS" -v "$V" -e 'show vehicle'
expect_out_match '^bias: braking, front share +0\.6000  \(default\)$'
expect_out_match '^drive +rear  \(default\)$'
expect_out_match '^drive, front share +0\.0000$'
expect_out_match '^  front +outboard  \(default\)$'
expect_out_match '^  rear +outboard  \(default\)$'
expect_out_match '^gravity \(weight, preload\) +no  \(default\)$'

# ---- each field read and shown ----
mk setup '  brake_bias = 0.65,   -- front share\n  drive = "all", drive_front = 0.35,\n  brakes = { front = "inboard" },\n  gravity = true,'
shows "$d/setup.lua" brake_bias=0.65 'drive="all"' drive_front=0.35 'brakes.front="inboard"' 'brakes.rear="outboard"' \
  gravity=true DEFAULTS brakes.rear
expect_exit 0 "$KS" -v "$d/setup.lua" -e 'show vehicle'
expect_out_match '^bias: braking, front share +0\.6500$'
expect_out_match '^drive +all$'
expect_out_match '^drive, front share +0\.3500$'
expect_out_match '^  front +inboard$'
expect_out_match '^  rear +outboard  \(default\)$'
expect_out_match '^gravity \(weight, preload\) +yes$'
# the other drives: the front share follows from the driven axle; all
# without a share splits the traction equally
mk front '  drive = "front", brakes = { rear = "inboard", front = "outboard" }, gravity = false,'
shows "$d/front.lua" brake_bias=0.6 'drive="front"' drive_front=1 'brakes.front="outboard"' 'brakes.rear="inboard"' \
  gravity=false DEFAULTS brake_bias brakes.front gravity
mk all '  drive = "all", brake_bias = 0, brakes = {},'
shows "$d/all.lua" brake_bias=0 'drive="all"' drive_front=0.5 'brakes.front="outboard"' 'brakes.rear="outboard"' \
  gravity=false DEFAULTS drive_front brakes.front brakes.rear gravity
expect_exit 0 "$KS" -v "$d/all.lua" -e 'show vehicle'
expect_out_match '^drive, front share +0\.5000  \(default\)$'
expect_out_match '^bias: braking, front share +0\.0000$'
mk ends '  brake_bias = 1, drive = "all", drive_front = 1,'
shows "$d/ends.lua" brake_bias=1 drive_front=1 DEFAULTS brakes.front brakes.rear gravity
# a vehicle{} that is no tail call reads them the same
sed -e 's/^return vehicle {/local v = vehicle {/' "$d/setup.lua" > "$d/local.lua"; echo 'return v' >> "$d/local.lua"
shows "$d/local.lua" brake_bias=0.65 'drive="all"' drive_front=0.35 'brakes.front="inboard"' gravity=true DEFAULTS brakes.rear

# ---- every bad value refused: the file, the line, the field; the model unchanged ----
# the model a failed load must leave: the setup vehicle, none of its fields at their defaults
expect_exit 0 "$KS" -v "$d/setup.lua" --json -e 'show vehicle'
before=$(out)
# bad NAME FIELD-ERE MESSAGE-ERE: the file NAME is refused at the line of
# FIELD-ERE with MESSAGE-ERE, in one line, on its own and by load in a session
bad() {
  line=$(line_of "$d/$1.lua" "$2")
  [ -n "$line" ] || { fail "$1: no line matches /$2/"; return; }
  expect_exit 1 "$KS" -v "$d/$1.lua" -e 'show vehicle'
  expect_err_match "^kinestat: $d/$1\.lua:$line: vehicle: $3"
  [ "$(err | wc -l)" = 1 ] || fail "$1: $(err | wc -l) lines of message"
  err | grep -qiw nan && fail "$1: NaN in the message: $(err)"
  out | grep -q . && fail "$1: output on stdout"
  printf 'load %s\nshow vehicle\n' "$d/$1.lua" | "$KS" --plain --json -v "$d/setup.lua" > "$d/after.out" 2> "$d/after.err"
  [ "$(tail -n 1 "$d/after.out")" = "$before" ] || fail "$1: a failed load changed the model: $(tail -n 1 "$d/after.out")"
  grep -q "$1\.lua:$line: vehicle: " "$d/after.err" || fail "$1: load in a session: $(cat "$d/after.err")"
}
share='expected the front share of the braking force, a number 0 \.\. 1'
mk bias_high '  brake_bias = 1.2,'
bad bias_high 'brake_bias = 1\.2' "brake_bias: $share \(got 1\.2\)$"
mk bias_neg '  drive = "rear",\n  brake_bias = -0.25,'
bad bias_neg 'brake_bias = -0\.25' "brake_bias: $share \(got -0\.25\)$"
mk bias_str '  brake_bias = "0.6",'
bad bias_str 'brake_bias = "0\.6"' "brake_bias: $share \(got '0\.6'\)$"
mk bias_nan '  brake_bias = 0/0,'
bad bias_nan 'brake_bias = 0/0' "brake_bias: $share \(got a number that is not finite\)$"
mk bias_inf '  brake_bias = math.huge,'
bad bias_inf 'brake_bias = math' "brake_bias: $share \(got a number that is not finite\)$"
mk drive_word '  drive = "both",'
bad drive_word 'drive = "both"' "drive: 'both' does not name the driven axle\(s\) \(accepted: rear, front, all\)$"
mk drive_num '  drive = 1,'
bad drive_num 'drive = 1' "drive: 1 does not name the driven axle\(s\) \(accepted: rear, front, all\)$"
mk drive_case '  drive = "Rear",'
bad drive_case 'drive = "Rear"' "drive: 'Rear' does not name the driven axle\(s\) \(accepted: rear, front, all\)$"
# drive_front only with drive = "all": named, whichever comes first
mk df_default '  drive_front = 0.4,'
bad df_default 'drive_front = 0\.4' "drive_front: only drive = \"all\" splits the traction force between the axles; this vehicle's drive is rear \(the default\)$"
mk df_front '  drive_front = 0.4,\n  drive = "front",'
bad df_front 'drive_front = 0\.4' "drive_front: only drive = \"all\" splits the traction force between the axles; this vehicle's drive is front$"
mk df_rear '  drive = "rear", drive_front = 0,'
bad df_rear 'drive_front = 0' "drive_front: only drive = \"all\" .* this vehicle's drive is rear$"
mk df_high '  drive = "all",\n  drive_front = 1.5,'
bad df_high 'drive_front = 1\.5' "drive_front: expected the front share of the traction force, a number 0 \.\. 1 \(got 1\.5\)$"
mk df_bool '  drive = "all",\n  drive_front = true,'
bad df_bool 'drive_front = true' "drive_front: expected the front share of the traction force, a number 0 \.\. 1 \(got boolean\)$"
mk brakes_word '  brakes = "inboard",'
bad brakes_word 'brakes = "inboard"' "brakes: expected \{ front = \"outboard\" \| \"inboard\", rear = \.\.\. \} \(got 'inboard'\)$"
# an unknown axle, a kind that is none: the line of the key in a table over several lines
mk brakes_axle '  brakes = {\n    front = "inboard",\n    middle = "inboard",\n  },'
bad brakes_axle 'middle = ' "brakes: unknown axle 'middle' \(front, rear\)$"
mk brakes_list '  brakes = { "inboard" },'
bad brakes_list 'brakes = [{] "inboard"' "brakes: unknown axle 1 \(front, rear\)$"
mk brakes_kind '  brakes = {\n    front = "outboard",\n    rear = "drum",\n  },'
bad brakes_kind 'rear = "drum"' "brakes\.rear: 'drum' is not where an axle's brakes can sit \(accepted: outboard, inboard\)$"
mk brakes_bool '  brakes = { front = true },'
bad brakes_bool 'brakes = [{] front = true' "brakes\.front: boolean is not where an axle's brakes can sit \(accepted: outboard, inboard\)$"
mk gravity_word '  gravity = "yes",'
bad gravity_word 'gravity = "yes"' "gravity: expected true or false \(got 'yes'\)$"
mk gravity_num '  gravity = 1,'
bad gravity_num 'gravity = 1' "gravity: expected true or false \(got 1\)$"
# a slip of a field's name: the message lists every field, the new ones too
mk slip '  gravity = true,\n  brake_bais = 0.6,'
bad slip 'brake_bais = ' "unknown field 'brake_bais' \(FL, FR, RL, RR, brake_bias, brakes, cg, drive, drive_front, front, gravity, mass, name, rear, tyre_radius\)$"
# a vehicle{} that is no tail call: the line of the field as well
sed -e 's/^return vehicle {/local v = vehicle {/' "$d/brakes_kind.lua" > "$d/local_bad.lua"; echo 'return v' >> "$d/local_bad.lua"
bad local_bad 'rear = "drum"' "brakes\.rear: 'drum' is not where"

# ---- save, then load: the same vehicle to the bit ----
# (0.1 + 0.2 needs 17 digits; -0 is 0)
mk bits '  brake_bias = 0.1 + 0.2, drive = "all", drive_front = 1 / 3,\n  brakes = { rear = "inboard", front = "inboard" }, gravity = true,'
for f in setup bits front all ends; do
  expect_exit 0 "$KS" -v "$d/$f.lua" --json -e 'show vehicle' -e "save $d/$f.saved.lua"
  out | sed -n 1p | sed 's/"file":"[^"]*"//' > "$d/$f.before"
  expect_exit 0 "$KS" -v "$d/$f.saved.lua" --json -e 'show vehicle' -e "save $d/$f.again.lua"
  out | sed -n 1p | sed 's/"file":"[^"]*"//' > "$d/$f.after"
  cmp -s "$d/$f.before" "$d/$f.after" || fail "$f: save then load: $(cat "$d/$f.before") became $(cat "$d/$f.after")"
  cmp -s "$d/$f.saved.lua" "$d/$f.again.lua" || fail "$f: a second save differs: $(diff "$d/$f.saved.lua" "$d/$f.again.lua")"
done
grep -q '"brake_bias":0.30000000000000004,' "$d/bits.before" || fail "0.1 + 0.2: $(cat "$d/bits.before")"
grep -q '"drive_front":0.3333333333333333,' "$d/bits.before" || fail "1 / 3: $(cat "$d/bits.before")"
# the fields as the file gives them, and only those
grep -A6 '^  cg = ' "$d/bits.saved.lua" | sed 's/ *--.*//' > "$d/bits.fields"
printf '%s\n' '  cg = {0, 0, 900},' '  brake_bias = 0.30000000000000004,' '  drive = "all",' \
  '  drive_front = 0.3333333333333333,' '  brakes = { front = "inboard", rear = "inboard" },' '  gravity = true,' \
  '  front = double_wishbone {' > "$d/bits.want"
cmp -s "$d/bits.want" "$d/bits.fields" || fail "the fields saved: $(diff "$d/bits.want" "$d/bits.fields")"
grep -A4 '^  cg = ' "$d/setup.saved.lua" | sed 's/ *--.*//' > "$d/setup.fields"
printf '%s\n' '  cg = {0, 0, 900},' '  brake_bias = 0.65,' '  drive = "all",' '  drive_front = 0.35,' \
  '  brakes = { front = "inboard" },' > "$d/setup.want"
cmp -s "$d/setup.want" "$d/setup.fields" || fail "the setup saved: $(diff "$d/setup.want" "$d/setup.fields")"
grep -Eq '^  (drive|brakes|drive_front|brake_bias) =' "$d/ends.saved.lua" || fail "ends: nothing saved"
grep -Eq '^  (brakes|gravity) =' "$d/ends.saved.lua" && fail "ends: a field it does not give was saved: $(grep -E '^  (brakes|gravity)' "$d/ends.saved.lua")"
# a vehicle that gives none saves none; -0 saves as 0
expect_exit 0 "$KS" -v "$V" -e "save $d/paper.saved.lua"
grep -Eq '^ *(brake_bias|drive|drive_front|brakes|gravity) *=' "$d/paper.saved.lua" && fail "the paper's vehicle saved a field it does not give"
mk negzero '  brake_bias = -0.0,'
expect_exit 0 "$KS" -v "$d/negzero.lua" -e "save $d/negzero.saved.lua"
grep -q '^  brake_bias = 0, ' "$d/negzero.saved.lua" || fail "-0: $(grep brake_bias "$d/negzero.saved.lua")"
shows "$d/negzero.saved.lua" brake_bias=0 DEFAULTS drive brakes.front brakes.rear gravity

# ---- save over a hand-written file: the values rewritten in place ----
mk hand '  brake_bias = 0.5,      -- a guess\n  drive = "front",\n  brakes = {\n    front = "outboard",   -- discs\n    rear = "outboard",\n  },\n  gravity = false,'
cp "$d/hand.lua" "$d/hand0.lua"
mk model '  brake_bias = 0.7, drive = "rear", brakes = { rear = "inboard" }, gravity = true,'
expect_exit 0 "$KS" -v "$d/model.lua" -e "save $d/hand.lua"
expect_out_match '^numbers rewritten in place \(comments kept\) +4$'
diff "$d/hand0.lua" "$d/hand.lua" | grep '^[<>]' > "$d/hand.diff"
printf '%s\n' '<   brake_bias = 0.5,      -- a guess' '<   drive = "front",' '>   brake_bias = 0.7,      -- a guess' \
  '>   drive = "rear",' '<     rear = "outboard",' '>     rear = "inboard",' '<   gravity = false,' '>   gravity = true,' > "$d/hand.want"
cmp -s "$d/hand.want" "$d/hand.diff" || fail "the hand-written file's values: $(cat "$d/hand.diff")"
expect_exit 0 "$KS" -v "$d/model.lua" --json -e 'show vehicle'
out | sed 's/"file":"[^"]*"//' > "$d/model.json"
expect_exit 0 "$KS" -v "$d/hand.lua" --json -e 'show vehicle'
out | sed 's/"file":"[^"]*"//' > "$d/hand.json"
cmp -s "$d/model.json" "$d/hand.json" || fail "the patched file loads to another vehicle: $(cat "$d/hand.json")"
# and back, to all-wheel drive with its share, through the same lines
sed -e 's/^  drive = "front",$/  drive = "all", drive_front = 0.5,/' -e '/^  gravity = false,$/d' "$d/hand0.lua" > "$d/hand2.lua"
cp "$d/hand2.lua" "$d/hand2.0.lua"
mk model2 '  brake_bias = 0.55, drive = "all", drive_front = 0.25, brakes = { front = "inboard" },'
expect_exit 0 "$KS" -v "$d/model2.lua" -e "save $d/hand2.lua"
diff "$d/hand2.0.lua" "$d/hand2.lua" | grep '^>' > "$d/hand2.diff"
printf '%s\n' '>   brake_bias = 0.55,      -- a guess' '>   drive = "all", drive_front = 0.25,' '>     front = "inboard",   -- discs' > "$d/hand2.want"
cmp -s "$d/hand2.want" "$d/hand2.diff" || fail "to all-wheel drive in place: $(cat "$d/hand2.diff")"
shows "$d/hand2.lua" brake_bias=0.55 'drive="all"' drive_front=0.25 'brakes.front="inboard"' 'brakes.rear="outboard"' \
  gravity=false DEFAULTS brakes.rear gravity
# what the file has no place for, or gives and the model does not: refused, the file unchanged
refused_save() { # refused_save MODEL HAND REGEX
  cp "$d/$2.lua" "$d/$2.keep"
  expect_exit 1 "$KS" -v "$d/$1.lua" -e "save $d/$2.lua"
  expect_err_match "save: $d/$2\.lua is a vehicle file written by hand .*: $3; save $d/$2\.lua force rewrites it"
  cmp -s "$d/$2.keep" "$d/$2.lua" || fail "a refused save changed $2.lua"
}
refused_save setup hand0 'the front share of the traction is not written as drive_front = N'
refused_save model hand2 'the file gives drive_front and the model leaves it to its default'
sed 's/^  gravity = false,$//' "$d/hand0.lua" > "$d/nogravity.lua"
refused_save model nogravity 'gravity is now on, and the file does not write gravity = true\|false'
cp "$V" "$d/paper_hand.lua"
refused_save model paper_hand 'the front share of the braking is not written as brake_bias = N'
mk bias_only '  brake_bias = 0.5,'
refused_save front bias_only 'the file gives brake_bias and the model leaves it to its default'
mk drive_only '  brake_bias = 0.6,'
mk front_bias '  brake_bias = 0.6, drive = "front",'
refused_save front_bias drive_only 'the drive is now front, and the file does not write drive = "\.\.\."'
mk brakes_only '  brake_bias = 0.6, drive = "front", brakes = { front = "outboard" },'
mk front_rear_in '  brake_bias = 0.6, drive = "front", brakes = { front = "outboard", rear = "inboard" },'
refused_save front_rear_in brakes_only 'the rear brakes are now inboard, and the file does not write brakes = \{ rear = "\.\.\." \}'
# force writes it anew
expect_exit 0 "$KS" -v "$d/model.lua" -e "save $d/nogravity.lua force"
grep -q '^  gravity = true,$' "$d/nogravity.lua" || fail "force: gravity not written"

# ---- the Chrono import: its vehicle keeps the defaults; a template keeps the vehicle's setup ----
C=tests/data/chrono
expect_exit 0 "$KS" -v "$d/setup.lua" --json -e "import chrono $C/vehicle/Vehicle_MacPherson.json tyre_radius=300" \
  -e 'show vehicle' -e 'undo' -e 'show vehicle' -e "import chrono $C/MacPhersonStrut.json axle=front" -e 'show vehicle'
out | sed -n 2p > "$d/chrono.json"
ks_lua "$d/chrono.json" <<'LUA' || fail "the Chrono vehicle's setup: $(head -c 400 "$d/chrono.json")"
local r = dofile("tests/json.lua").decode(io.lines(arg[1])())
assert(r.brake_bias == 0.6 and r.drive == "rear" and r.drive_front == 0 and r.brakes.front == "outboard" and
  r.brakes.rear == "outboard" and r.gravity == false, "not the defaults")
assert(table.concat(r.defaults, " ") == "brake_bias drive brakes.front brakes.rear gravity", table.concat(r.defaults, " "))
LUA
[ "$(out | sed -n 4p | sed 's/"redo":1/"redo":0/')" = "$before" ] || fail "undo of the import: $(out | sed -n 4p)"
out | sed -n 6p | grep -q '"brake_bias":0.65,"drive":"all","drive_front":0.35,"brakes":{"front":"inboard","rear":"outboard"},"gravity":true,"defaults":\["brakes.rear"\]' ||
  fail "a template import kept the setup: $(out | sed -n 6p)"
expect_exit 0 "$KS" -e "import chrono $C/vehicle/Vehicle_MacPherson.json tyre_radius=300" -e "save $d/chrono.lua"
grep -Eq '^ *(brake_bias|drive|drive_front|brakes|gravity) *=' "$d/chrono.lua" && fail "the Chrono vehicle saved a setup field"
expect_exit 0 "$KS" -v "$d/chrono.lua" -e 'analyze 3'
finish
