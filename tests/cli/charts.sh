# the guide's charts (man/figures) are current: `make charts` writes the data behind
# man/figures/*.png beside them, and the program exports the same today
. tests/lib.sh
expect_exit 0 $KS -v $V -e 'export gradient 0 7 build/tests/out/charts_gradient.csv' -e 'export geometry build/tests/out/charts_geometry.csv'
# the K&C sheets of wheel travel and steering
expect_exit 0 $KS -v $V -e 'export travel front -80 80 2 build/tests/out/charts_travel.csv' -e 'export steer -60 60 2 build/tests/out/charts_steer.csv'
# the load cases' charts: pitch, heave and roll against AX at AY 3, the g-g chart
expect_exit 0 $KS -v $V -e 'export pitch -6 4 0.5 model=linkage ay=3 build/tests/out/charts_pitch.csv' \
  -e 'export gg 5 5 0.5 model=linkage build/tests/out/charts_gg.csv'
for c in gradient geometry travel steer pitch gg; do
  [ -f man/figures/$c.png ] || fail "no man/figures/$c.png"
  cmp -s man/figures/$c.csv build/tests/out/charts_$c.csv || fail "man/figures/$c.png is stale: run make charts"
done
# the figure shows the roll gradient the data gives (10.08 deg/g; cornering table: 3.053 deg at 3 m/s^2)
ks_lua <<'LUA' || fail "gradient data"
local rows = {}
for l in io.lines("build/tests/out/charts_gradient.csv") do rows[#rows + 1] = l end
assert(rows[1] == "ay,roll_deg,pitch_deg", rows[1])
local ay, roll = rows[8]:match("^([^,]+),([^,]+),")
assert(tonumber(ay) == 3 and math.abs(tonumber(roll) - 3.053) < 0.01, rows[8])
LUA
# the K&C sheet shows the front roll centre of wheel geometry (50.16 mm) at no travel
grep -q '^0,[^,]*,[^,]*,50\.16' build/tests/out/charts_travel.csv || fail "the travel sheet's row at 0: $(grep '^0,' build/tests/out/charts_travel.csv)"
finish
