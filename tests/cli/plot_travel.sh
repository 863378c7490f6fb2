# plot travel / plot steer: the K&C sheets drawn by gnuplot
. tests/lib.sh
need gnuplot
o=build/tests/out/plot_travel
mkdir -p $o; rm -f $o/*.png $o/*.svg
expect_exit 0 $KS -v $V --json -e "plot travel front -80 80 2 to $o/kc.png size 800x700" \
  -e "plot steer -60 60 2 to $o/steer.svg" -e "plot travel FL 250 400 10 camber toe to $o/reach.png" \
  -e "plot travel RL -40 40 4 camber other_camber body_roll mode=roll to $o/roll.png"
out > $o/out.jsonl
for f in kc.png steer.svg reach.png roll.png; do [ -s $o/$f ] || fail "no chart $o/$f"; done
grep -q '</svg>' $o/steer.svg || fail "the steer chart is not a whole SVG"
ks_lua <<'LUA' || fail "plot travel records"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/plot_travel/out.jsonl") do r[#r + 1] = json.decode(l) end
local kc, st, reach, roll = r[1], r[2], r[3], r[4]
assert(kc.terminal and kc.chart == "travel" and #kc.rows == 81 and kc.x == "travel_mm")
local k = {}
for key in pairs(kc.rows[1]) do k[#k + 1] = key end
table.sort(k)
assert(table.concat(k, " ") == "camber_deg roll_centre_height_mm toe_deg travel_mm", table.concat(k, " "))
assert(math.abs(kc.rows[41].roll_centre_height_mm - 50.16) < 5e-3, "the sheet's roll centre at 0: 50.16 mm")
assert(st.chart == "steer" and #st.rows == 61 and st.rows[1].angle_left_deg and st.rows[1].ackermann_pct)
assert(reach.stopped == true and reach.stopped_at_mm == 310 and #reach.rows == 6, "the rows up to the reach are drawn")
assert(roll.mode == "roll" and roll.rows[1].other_camber_deg and roll.rows[1].body_roll_deg)
LUA
finish
