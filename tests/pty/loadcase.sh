#!/bin/sh
# tests/pty/loadcase.sh - the dashboard's load-case panel: after brake,
# accel or corner AY ax=AX it says which case it shows, its AX, the pitch
# beside the roll and heave (the paper's vehicle, lateral forces through the
# links, bias 0.6: brake 5 pitch 1.0730 deg, heave -6.471 mm; accel 3
# -0.6681 deg, +7.202 mm; corner 3 ax=-4 roll 2.6395, pitch 0.8839 deg)
# and the sign of AX; with a baseline pinned, each figure's change since
# the baseline's own solve of the same load case (the batch's, computed
# here); at 120x40, 200x60 and 80x24 (one F2 away).  The geometry panel's
# anti-features of the selected axle, in braking and in traction.
# Every wait polls the screen in a bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
# the batch's figures of the moved model: brake 5 and the baseline's
"$KS" -v vehicles/zhou2020.lua --json -e 'brake 5 model=linkage' -e 'set front.N3 dz=+20' -e 'brake 5 model=linkage' \
  > "$tmp/batch.jsonl" || fail "the batch"
T=$tmp ks_lua <<'LUA' > "$tmp/delta" || fail "the batch's figures"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/batch.jsonl") do r[#r + 1] = json.decode(l) end
local b, m = r[1], r[3]
local function d(x) local s = string.format("%.4f", x); return (x > 0 and "+" or "") .. s end
print(string.format("%.4f %s %.4f %s", m.pitch_deg, d(m.pitch_deg - b.pitch_deg), m.heave_mm, d(m.heave_mm - b.heave_mm)))
LUA
read pitch dpitch heave dheave < "$tmp/delta"

start lc KINESTAT_LAYOUT="$tmp/layout"
wait_for 'kinestat> *$' "the prompt"
wait_for 'cornering \(the last corner AY\)' "the panel before any load case"
wait_for 'AY>0 left turn; roll>0 left side up;' "the sign conventions"
keys 'brake 5 model=linkage' Enter
wait_for '^done: brake 5' "brake 5"
wait_for 'braking \(the last brake DECEL\)' "the panel says braking"
wait_for 'AX -5\.000 m/s\^2, load model linkage' "AX and the model"
wait_for 'roll +0\.0000 deg' "no roll in a straight line"
wait_for 'pitch +1\.0730 deg' "brake 5's pitch 1.0730"
wait_for 'heave +-6\.4713 mm' "brake 5's heave -6.471"
wait_for 'AX>0 accelerating; pitch>0 nose down;' "the sign of AX and pitch"
wait_for 'struts: force change, compression>0' "the struts' sign"
keys 'accel 3 model=linkage' Enter
wait_for '^done: accel 3' "accel 3"
wait_for 'traction \(the last accel AX\)' "the panel says traction"
wait_for 'AX 3\.000 m/s\^2, load model linkage' "AX 3"
wait_for 'pitch +-0\.6681 deg' "accel 3's pitch -0.6681"
wait_for 'heave +7\.2023 mm' "accel 3's heave 7.202"
keys 'corner 3 ax=-4 model=linkage' Enter
wait_for '^done: corner 3 ax=-4' "corner 3 ax=-4"
wait_for 'combined \(the last corner AY ax=AX\)' "the panel says combined"
wait_for 'AY 3\.000 AX -4\.000 m/s\^2, linkage' "AY and AX"
wait_for 'roll +2\.6395 deg' "the combined roll 2.6395"
wait_for 'pitch +0\.8839 deg' "the combined pitch 0.8839"
keys 'corner 3' Enter
wait_for '^done: corner 3 *$' "corner 3"
wait_for 'cornering \(the last corner AY\)' "the panel says cornering again"
wait_for 'AY 3\.000 m/s\^2, load model paper' "AY alone"
wait_for 'roll +3\.0526 deg' "corner 3's roll"
wait_for 'pitch>0 nose down; strut forces are' "a cornering's signs"

# a baseline, the top mount 20 mm up, brake 5: the changes since the
# baseline's own brake 5 (not compare's cornering)
T resize-window -t ks -x 200 -y 60
wait_for '\| 200x60 \|' "the status bar at 200x60"
keys 'baseline' Enter
wait_for 'baseline pinned \|' "the baseline"
keys 'set front.N3 dz=+20' Enter
wait_for 'changed: set front\.N3 dz=\+20' "the move"
keys 'brake 5 model=linkage' Enter
wait_for "pitch +$(literal "$pitch") deg $(literal "$dpitch")( |\$)" "the moved model's pitch $pitch and its change $dpitch"
wait_for "heave +$(literal "$heave") mm +$(literal "$dheave")( |\$)" "the heave $heave and its change $dheave"
wait_for 'roll +0\.0000 deg 0( |$)' "the roll's change 0"

# at 80x24: the panel whole on its page, one F2 away at most
T resize-window -t ks -x 80 -y 24
wait_for '\| 80x24 \|' "the status bar at 80x24"
to_page 'braking (the last'
[ "$page" -le 2 ] || fail "the load case is on page $page at 80x24"
wait_for 'braking \(the last brake DECEL\)' "the panel at 80x24"
wait_for "pitch +$(literal "$pitch") deg $(literal "$dpitch")( |\$)" "the pitch and its change at 80x24"
wait_for 'AX>0 accelerating; pitch>0 nose down;' "the signs at 80x24"
keys 'quit!' Enter
ended lc 0

# ---- the geometry panel: the selected axle's anti-features ---------------------
# in braking and in traction (the paper's vehicle: anti-dive 9.714 %, rear
# anti-lift 47.779 %, rear anti-squat 66.544 %, the front not driven; with
# drive all, 30 % front: front anti-lift 100 tan(theta_W) L/h 0.3 = 100 x
# 0.00290 x 3 x 0.3 = 0.261 %), and their change since a baseline (the
# batch's geometry before and after the move, computed here)
awk '{ print } /^  mass = 1000,/ { print "  drive = \"all\", drive_front = 0.3," }' vehicles/zhou2020.lua > "$tmp/awd.lua"
"$KS" -v vehicles/zhou2020.lua --json -e geometry -e 'set rear.N13 dz=+20' -e geometry > "$tmp/anti.jsonl" || fail "the batch's geometry"
T=$tmp ks_lua <<'LUA' > "$tmp/anti" || fail "the batch's anti-features"
local t = dofile("tests/rows.lua")
local r = t.lines(os.getenv("T") .. "/anti.jsonl")
local a, b = r[1].axles.rear, r[3].axles.rear
local function d(x) return string.format("%s%.2f", x > 0 and "+" or "", x) end
print(string.format("%.2f %s %.2f %s", b.anti_braking_pct, d(b.anti_braking_pct - a.anti_braking_pct),
  b.anti_traction_pct, d(b.anti_traction_pct - a.anti_traction_pct)))
LUA
read lift dlift squat dsquat < "$tmp/anti"
start anti KINESTAT_LAYOUT="$tmp/layout"
T resize-window -t ks -x 200 -y 60
wait_for '\| 200x60 \|' "the status bar at 200x60"
wait_for 'anti-dive front +9\.71 %' "the front's anti-dive 9.71 %"
wait_for 'anti-lift front +not driven' "the front not driven"
keys 'select RL' Enter
wait_for 'wheel RL \(geometry\)' "RL selected"
wait_for 'anti-lift rear +47\.78 %' "the rear's anti-lift in braking 47.78 %"
wait_for 'anti-squat rear +66\.54 %' "the rear's anti-squat 66.54 %"
keys 'baseline' Enter
wait_for 'baseline pinned \|' "the baseline"
keys 'set rear.N13 dz=+20' Enter
wait_for 'changed: set rear\.N13 dz=\+20' "the move"
wait_for "anti-lift rear +$(literal "$lift") % +$(literal "$dlift")( |\$)" "the anti-lift $lift and its change $dlift"
wait_for "anti-squat rear +$(literal "$squat") % +$(literal "$dsquat")( |\$)" "the anti-squat $squat and its change $dsquat"
keys 'quit!' Enter
ended anti 0
start awd
wait_for 'kinestat> *$' "the prompt"
keys "load $tmp/awd.lua" Enter
wait_for '^changed: load ' "the all-wheel-drive vehicle"
wait_for 'anti-lift front +0\.26 %' "the front's anti-lift 0.26 % with 30 % of the drive"
keys 'quit!' Enter
ended awd 0
finish
