# export travel / export steer: the rows plot draws, as CSV with the units in
# the column names; the columns the QUANTITY words name, else the K&C sheet's
. tests/lib.sh
o=build/tests/out/export_travel
mkdir -p $o
expect_exit 0 $KS -v $V --json -e "export travel front -80 80 2 $o/kc.csv" -e "export travel FL -10 10 5 K camber_gain scrub $o/q.csv" \
  -e "export steer -10 10 5 $o/steer.csv" -e 'travel FL -80 80 2' -e "export travel FL 290 320 10 $o/reach.csv"
out > $o/out.jsonl
[ "$(head -1 $o/kc.csv)" = "travel_mm,camber_deg,toe_deg,roll_centre_height_mm" ] || fail "the K&C columns: $(head -1 $o/kc.csv)"
[ "$(head -1 $o/q.csv)" = "travel_mm,K_N_per_mm,camber_gain_deg_per_mm,scrub_mm" ] || fail "the chosen columns: $(head -1 $o/q.csv)"
[ "$(head -1 $o/steer.csv)" = "rack_mm,angle_left_deg,angle_right_deg,ackermann_pct" ] || fail "steer columns: $(head -1 $o/steer.csv)"
grep -q '^0,[^,]*,[^,]*,$' $o/steer.csv || fail "straight ahead the Ackermann is an empty field: $(cat $o/steer.csv)"
[ "$(wc -l < $o/reach.csv)" = 3 ] || fail "a travel across the reach exports the rows before it"
ks_lua <<'LUA' || fail "export writes the rows of travel"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines("build/tests/out/export_travel/out.jsonl") do r[#r + 1] = json.decode(l) end
assert(r[1].exported == "travel" and r[1].rows == 81 and r[5].rows == 2)
local rows, i = r[4].rows, 0
for l in io.lines("build/tests/out/export_travel/kc.csv") do
  if i > 0 then
    local t, c, toe, rc = l:match("^([^,]+),([^,]+),([^,]+),([^,]+)$")
    local row = rows[i]
    for _, p in ipairs({ { t, row.travel_mm }, { c, row.camber_deg }, { toe, row.toe_deg }, { rc, row.roll_centre_height_mm } }) do
      assert(math.abs(tonumber(p[1]) - p[2]) <= 1e-9 * math.max(1, math.abs(p[2])), l)
    end
  end
  i = i + 1
end
assert(i == 82, "a header and 81 rows")
LUA
expect_exit 1 $KS -v $V -e "export travel FL -10 10 5 camber camber $o/x.csv"
expect_err_match "export travel: quantity 'camber' is given twice"
expect_exit 1 $KS -v $V -e "export steer -10 10 5 toe $o/x.csv"
expect_err_match "export steer: unknown quantity 'toe' \(accepted: angle_left, angle_right, inner, outer, ackermann,"
finish
