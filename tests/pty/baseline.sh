#!/bin/sh
# tests/pty/baseline.sh - after `baseline` the dashboard shows each
# figure's change since it (the Δ columns): how far each hardpoint moved, dK,
# the roll stiffness of each axle and its share, the wheel loads, the wheel
# geometry; and the roll stiffness/wheel loads panel's own figures.
# The figures are the batch's, from
#   kinestat -v vehicles/zhou2020.lua -e baseline -e 'set front.N3 dz=+28' -e compare
#   kinestat vehicles/zhou2020.lua --json -e 'analyze 3' -e 'corner 3' -e geometry
#     (before and after each move)
#   kinestat vehicles/elastic_zhou2020.lua --json -e 'corner 3' -e 'analyze 3'
# (man/guide/workbench.md and the man page quote these rows.)
# Every wait polls the screen in a bounded loop: nothing depends on timing.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh

# ---- the paper's vehicle: a baseline, then moves -------------------------------
start base KINESTAT_LAYOUT="$tmp/layout"
T resize-window -t ks -x 200 -y 60   # every panel on one page
wait_for '\| 200x60 \|' "the status bar at 200x60"
wait_in "cat $tmp/layout" '^page 1 1$' "one page of panels at 200x60"
# before the baseline: no Δ anywhere
wait_for 'front +459\.2 +51\.8 +0\.0 *($| )' "front's roll stiffness (analyze: 459.186 N m/deg, 51.778 %)"
grep -q 'dK\|moved\|dtotal' "$tmp/screen" && fail "a Δ column before any baseline"
keys 'baseline' Enter
wait_for 'baseline pinned \|' "the status bar's baseline pinned"
wait_for '  moved ' "the hardpoints' moved column"
wait_for 'K N/mm +dK spr rk' "the corners' dK column"
wait_for 'axle +total +% +bar +dtotal +d%' "the roll stiffness panel's Δ columns"
wait_for 'FL +30\.0 +0\.8600 +22\.187 +0 +on +5' "FL's dK 0 at the baseline"
wait_for 'caster +3\.481 deg +0( |$)' "caster's Δ 0 at the baseline"

# the strut's top mount 28 mm up: K FL 22.1871 -> 22.7209 (compare: +0.5338),
# the front's roll stiffness 459.186 -> 470.234 N m/deg (+11.0), its share
# 51.778 -> 52.372 % (+0.6; compare's front share change 0.5934)
keys 'set front.N3 dz=+28' Enter
wait_for 'changed: set front\.N3 dz=\+28' "the move"
wait_for 'FL +30\.0 +0\.8703 +22\.721 +\+0\.534 +on +5' "FL's dK +0.534"
wait_for 'FR +30\.0 +0\.8703 +22\.721 +\+0\.534 +on +5' "FR's dK +0.534"
wait_for 'RL +30\.0 +0\.8408 +21\.210 +0 +on +5' "RL's dK 0"
wait_for 'N3 +strut_upper +1401\.500 +420\.000 +700\.000 +28\.00( |$)' "N3 moved 28.00 mm"
wait_for 'front +470\.2 +52\.4 +0\.0 +\+11\.0 +\+0\.6( |$)' "front's roll stiffness with its Δ (+11.0, +0.6)"
wait_for 'rear +427\.6 +47\.6 +0\.0 +0 +-0\.6( |$)' "rear's roll stiffness with its Δ (0, -0.6)"
# the wheel geometry does not depend on the strut: its Δ are 0
wait_for 'KPI +8\.467 deg +0( |$)' "KPI's Δ 0 after the strut move"
wait_for 'roll centre front +50\.16 mm +0( |$)' "the front roll centre's Δ 0 after the strut move"

# corner 3: the wheel loads (static + change) and their change since the
# baseline's own corner 3: FL 1529.221 -> 1518.802, FR 3346.714 -> 3356.876,
# RL 1608.428 -> 1619.028, RR 3322.285 -> 3311.942 N
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner"
wait_for 'wheel load N = static \+ change' "the wheel loads' label: each figure is static + change"
wait_for ' load N d base +load N d base' "the columns: the load, then its change against the baseline"
wait_for 'FL +1518\.8 +-10\.4 +FR +3356\.9 +\+10\.2( |$)' "the front wheel loads and their Δ"
wait_for 'RL +1619\.0 +\+10\.6 +RR +3311\.9 +-10\.3( |$)' "the rear wheel loads and their Δ"
wait_for 'roll +3\.0151 deg -0\.0375' "the roll and its Δ (compare: 3.0526 -> 3.0151)"
wait_for 'pitch>0 nose down; strut forces are' "the sign note (strut forces)"
wait_for 'changes from static, compression>0' "the sign note (changes from static)"

# the lower strut joint 10 mm outward: moved 10.00 (|d|), FL's K 22.4402 (+0.253)
keys 'set FL.N1 dy=+10' Enter
wait_for 'changed: set FL\.N1 dy=\+10' "the relative move"
wait_for 'N1 +strut_lower +1340\.000 +660\.000 +205\.000 +10\.00( |$)' "FL N1 moved 10.00 mm"
wait_for 'FL +30\.0 +0\.8649 +22\.440 +\+0\.253 +on +5' "FL's dK +0.253 (both moves)"
wait_for 'FR +30\.0 +0\.8703 +22\.721 +\+0\.534 +on +5' "FR's dK still +0.534"

# the upper ball joint 10 mm up: the wheel geometry changes (geometry before
# and after: caster 3.4807 -> 3.4106, KPI 8.4672 -> 8.2986, scrub 3.2291 ->
# 3.8366 mm, front roll centre 50.1608 -> 62.3675 mm; camber and toe 0)
keys 'set front.N4 dz=+10' Enter
wait_for 'changed: set front\.N4 dz=\+10' "the ball joint's move"
wait_for 'camber +0\.000 deg +0( |$)' "camber's Δ 0"
wait_for 'toe +0\.000 deg +0( |$)' "toe's Δ 0"
wait_for 'caster +3\.411 deg +-0\.070( |$)' "caster's Δ -0.070"
wait_for 'KPI +8\.299 deg +-0\.169( |$)' "KPI's Δ -0.169"
wait_for 'scrub radius +3\.84 mm +\+0\.61( |$)' "the scrub radius's Δ +0.61"
wait_for 'roll centre front +62\.37 mm +\+12\.21( |$)' "the front roll centre's Δ +12.21"
wait_for 'N4 +upper_ball_joint +1330\.000 +664\.500 +697\.000 +10\.00( |$)' "N4 moved 10.00 mm"

# at 80x24 the hardpoints panel is wide enough for dX dY dZ; the Δ columns
# fit the panels, which stay inside their rectangles (tests/pty/layout.sh)
T resize-window -t ks -x 80 -y 24
wait_for '\| 80x24 \|' "the status bar at 80x24"
wait_for 'moved dX +dY +dZ *$' "the hardpoints' dX dY dZ columns at 80 columns"
wait_for '^ N1 +strut_lower +1340\.000 +660\.000 +205\.000 +0 +\+10\.0 +0 *$' "FL N1 moved 0 +10 0"
wait_for '^ N3 +strut_upper +1401\.500 +420\.000 +700\.000 +0 +0 +\+28\.0 *$' "FL N3 moved 0 0 +28"
# the page with the geometry: its rows whole, with their Δ
to_page 'roll centre front'
wait_for '^ roll centre front +62\.37 mm +\+12\.21 *$' "the roll centre row whole at 80 columns"
keys 'quit!' Enter
ended base 0

# ---- the elastic vehicle: the roll stiffness and wheel loads panel itself -------
start elastic
T resize-window -t ks -x 200 -y 60
wait_for '\| 200x60 \|' "the status bar at 200x60"
keys 'load vehicles/elastic_zhou2020.lua' Enter
wait_for 'front bar, tyres and bushings' "the elastic vehicle"
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner"
wait_for 'roll stiffness \(N m/deg\), wheel loads' "the panel's title"
wait_for 'axle +total +% +bar( |$)' "its columns (no baseline: no Δ)"
wait_for 'front +1149\.2 +75\.4 +1365\.4( |$)' "front: 1149.2 N m/deg, 75.4 %, the bar 1365.4"
wait_for 'rear +374\.7 +24\.6 +0\.0( |$)' "rear: 374.7 N m/deg, 24.6 %"
wait_for 'FL +1111\.9 +FR +3756\.9( |$)' "the front wheel loads"
wait_for 'RL +2033\.1 +RR +2904\.7( |$)' "the rear wheel loads"
# static + change: the four add to m g (1000 kg x 9.80665 m/s^2)
sum=$(sed -n 's/.* FL  *\([0-9.]*\)  *FR  *\([0-9.]*\).*/\1 \2/p; s/.* RL  *\([0-9.]*\)  *RR  *\([0-9.]*\).*/\1 \2/p' "$tmp/screen" |
  awk '{ s += $1 + $2 } END { printf "%.1f", s }')
[ "$sum" = 9806.6 ] || fail "the wheel loads add to $sum N, not m g = 9806.6 N"
keys 'quit!' Enter
ended elastic 0

[ "$fails" = 0 ] && echo "pty baseline: all checks passed"
[ "$fails" = 0 ]
