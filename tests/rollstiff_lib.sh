# tests/rollstiff_lib.sh - the vehicles of the roll-stiffness tests,
# sourced after tests/lib.sh: variant NAME FRONT REAR writes
# $T/NAME.lua, vehicles/zhou2020.lua with the line FRONT added to its front
# suspension and REAR to its rear one (either may be empty).
# (under /tmp whatever TMPDIR says: a message names the whole path only
# while it is shorter than Lua's chunk names)
T=$(mktemp -d /tmp/ks_rollstiff.XXXXXX); trap 'rm -rf "$T"' EXIT
variant() {
  awk -v f="$2" -v r="$3" '{ print }
    /front = double_wishbone \{/ && f != "" { print "    " f "," }
    /rear = multilink \{/ && r != "" { print "    " r "," }' vehicles/zhou2020.lua > "$T/$1.lua"
}
# the anti-roll bar the roll-stiffness tests put on the front axle, 20 N m per degree
BAR='antiroll_bar = { pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400}, rate = 20 }'
