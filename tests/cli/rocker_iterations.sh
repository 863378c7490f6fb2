# corner's iterations with rockers: the linear step takes the rocker's
# progression (the spring's force times the change of the motion ratio per
# mm, and the bar's and heave spring's through the rocker), so a vehicle
# with rockers converges in as many iterations as the paper's vehicle; the
# paper's vehicle and the other types keep theirs (their step is the
# paper's), and the converged answers stay those of the exact check.
. tests/lib.sh
scratch rockit
R="$T/rocker.lua"
A="$T/rockall.lua"
sed 's|^    spring_on = "carrier",|&\
    rocker = { rod_on = "lower_arm", rod = { {1350, 700, 215}, {1350, 440, 640} },\
               axis = { {1300, 380, 600}, {1400, 380, 600} },\
               spring = { {1350, 400, 680}, {1350, 150, 700} } },|' $V > "$R"
cmp -s $V "$R" && fail "the rocker not inserted"
# the worked example of the rockers' guide: a bar on the rockers and a heave spring
sed 's|^               spring = { {1350, 400, 680}, {1350, 150, 700} } },|&\
    antiroll_bar = { pivot = {1250, 430, 500}, arm = {1350, 430, 500}, link = {1350, 430, 600}, rate = 10,\
                     link_on = "rocker" },\
    heave_spring = { rate = 50, left = {1350, 380, 650}, right = {1350, -380, 650} },|' "$R" > "$A"
grep -q heave_spring "$A" || fail "the bar and the heave spring not inserted"

# iterations VEHICLE COMMAND: corner's iterations, and its answer against
# the exact check's (Newton on the virtual work, another solver): roll and
# pitch within 1e-6 deg, heave within 1e-5 mm
iterations() {
  expect_exit 0 $KS -v "$1" --json -e "$2 check"
  out > "$T/out.json"
  ks_lua <<LUA || fail "$1 $2: not converged to the exact check's answer"
local t = dofile("tests/rows.lua")
local r = t.lines("$T/out.json")
local s = r[1]
local c = s.check
assert(s.converged, "not converged")
t.near(s.roll_deg, c.roll_deg, 1e-6, "roll")
t.near(s.pitch_deg, c.pitch_deg, 1e-6, "pitch")
t.near(s.heave_mm, c.heave_mm, 1e-5, "heave")
print(s.iterations)
LUA
}
# want VEHICLE COMMAND N: corner takes N iterations
want() {
  got=$(iterations "$1" "$2" | tail -n 1)
  [ "$got" = "$3" ] || fail "$(basename "$1") '$2': $got iterations, want $3"
}
# the paper's vehicle and the types without rockers: their own counts
want $V 'corner 3' 6
want $V 'corner 5' 7
want $V 'corner 3 gravity=on' 9
want vehicles/macpherson.lua 'corner 3' 6
want vehicles/elastic_zhou2020.lua 'corner 3' 5
want vehicles/semi_trailing.lua 'corner 3' 4
# rockers: as many as the paper's vehicle, or fewer (9, 7, 4 and 11
# before the step took the rocker's progression)
want "$R" 'corner 3' 6
want "$A" 'corner 3' 5
want "$A" 'corner 5' 6
want vehicles/fs_pushrod.lua 'corner 3' 3
want "$R" 'corner 3 gravity=on' 8
# the worked example's figures, as the guide shows them
expect_exit 0 $KS -v "$A" -e 'corner 3'
expect_out_match '^roll +1\.7295  deg$'
expect_out_match '^iterations +5$'
finish
