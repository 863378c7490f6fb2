# plot: every chart written to PNG is a PNG of the requested size, the CSV
# export behind it holds the numbers of the command it shows, and for each
# kind of chart the export is exactly the rows of the plot record (the
# paper's vehicle: roll 3.053 deg at AY 3)
. tests/lib.sh
need gnuplot
D=build/tests/out/plot.$$
mkdir -p $D
# png_size FILE: "WIDTH HEIGHT" from the IHDR chunk, after checking the signature
png_size() {
  sig=$(od -An -tu1 -N8 "$1" | tr -s ' ' | sed 's/^ //;s/ $//')
  [ "$sig" = "137 80 78 71 13 10 26 10" ] || { echo "not-a-png"; return; }
  set -- $(od -An -tu1 -j16 -N8 "$1")
  echo "$(( ($1 << 24) | ($2 << 16) | ($3 << 8) | $4 )) $(( ($5 << 24) | ($6 << 16) | ($7 << 8) | $8 ))"
}
expect_png() { # expect_png FILE W H
  got=$(png_size "$1")
  [ "$got" = "$2 $3" ] || fail "$1: PNG size '$got', want '$2 $3'"
}

expect_exit 0 $KS -v $V --json -e 'corner 3' \
  -e "plot roll to $D/roll.png size 640x480" -e "export roll $D/roll.csv" \
  -e "plot springs to $D/springs.png" -e "export springs $D/springs.csv" \
  -e "plot cg to $D/cg.png size 700x900" -e "export cg $D/cg.csv" \
  -e "plot gradient 0 6 1.5 to $D/gradient.png size 900x500" -e "export gradient 0 6 1.5 $D/gradient.csv" \
  -e 'corner 0' -e 'corner 1.5' -e 'corner 3' -e 'corner 4.5' -e 'corner 6' \
  -e "plot geometry front to $D/geometry.png size 1000x750" -e "export geometry front $D/geometry.csv" \
  -e 'sweep ay 0 2 0.5' -e "plot sweep to $D/sweep.png size 320x240" -e "export sweep $D/sweep.csv"
out > $D/plot.jsonl
expect_png $D/roll.png 640 480
expect_png $D/springs.png 800 600
expect_png $D/cg.png 700 900
expect_png $D/gradient.png 900 500
expect_png $D/geometry.png 1000 750
expect_png $D/sweep.png 320 240

D=$D ks_lua <<'LUA' || fail "the CSV behind the charts does not hold the command's numbers"
local json = dofile("tests/json.lua")
local D = os.getenv("D")
local r = {}
for l in io.lines(D .. "/plot.jsonl") do r[#r + 1] = json.decode(l) end
assert(#r == 19, "19 JSON lines, got " .. #r)
local function csv(name) return dofile("tests/rows.lua").csv(D .. "/" .. name) end
local function near(a, b, t, what) assert(type(a) == "number" and math.abs(a - b) <= t,
  string.format("%s = %s, want %.10g", what, tostring(a), b)) end
local c = r[1]
-- plot roll (Fig. 17): one row per iteration, the last one the corner result
local roll, head = csv("roll.csv")
assert(table.concat(head, ",") == "iteration,roll_deg,pitch_deg", "roll.csv header " .. table.concat(head, ","))
assert(#roll == c.iterations + 1, "roll.csv rows " .. #roll)
near(roll[#roll].roll_deg, c.roll_deg, 1e-8, "last roll row")
near(roll[#roll].roll_deg, 3.053, 0.001, "cornering table roll")
near(roll[#roll].pitch_deg, c.pitch_deg, 1e-8, "last pitch row")
assert(roll[1].roll_deg == 0 and roll[1].iteration == 0, "first row is the design position")
for i, h in ipairs(c.history) do near(roll[i].roll_deg, h.roll_deg, 1e-8, "roll row " .. i) end
-- the plot record holds the same rows, and says where it went
local p = r[2]
assert(p.output == D .. "/roll.png" and p.size[1] == 640 and p.size[2] == 480, "plot record output/size")
assert(p.terminal == "pngcairo" or p.terminal == "png", "terminal " .. tostring(p.terminal))
assert(#p.rows == #roll)
near(p.rows[#p.rows].roll_deg, c.roll_deg, 1e-12, "plot record last row")
assert(r[3].file == D .. "/roll.csv" and r[3].rows == #roll, "export record")
-- springs (Fig. 13): the virtual-spring length changes of the history
local sp = csv("springs.csv")
for i, h in ipairs(c.history) do
  for k, n in ipairs({ "FL", "FR", "RL", "RR" }) do near(sp[i]["dl_" .. n .. "_mm"], h.dl[k], 1e-7, "dl " .. n .. " row " .. i) end
end
-- cg (Figs. 14-15)
local cg = csv("cg.csv")
near(cg[#cg].cg_x_mm, c.cg[1], 1e-7, "cg x"); near(cg[#cg].cg_y_mm, c.cg[2], 1e-7, "cg y")
near(cg[#cg].cg_z_mm, c.cg[3], 1e-7, "cg z"); near(cg[#cg].cg_y_mm, -47.93, 0.01, "cornering table cg y")
-- gradient: the rows are `corner` at those AY; the roll gradient is their least-squares slope per g
local g = csv("gradient.csv")
assert(#g == 5, "gradient rows " .. #g)
local sx, sy, sxx, sxy = 0, 0, 0, 0
for i = 1, 5 do
  local cr = r[9 + i]
  near(g[i].ay, cr.ay, 1e-12, "gradient ay " .. i)
  near(g[i].roll_deg, cr.roll_deg, 1e-8, "gradient roll at AY " .. cr.ay)
  near(g[i].pitch_deg, cr.pitch_deg, 1e-8, "gradient pitch at AY " .. cr.ay)
  local x = cr.ay / 9.80665
  sx, sy, sxx, sxy = sx + x, sy + cr.roll_deg, sxx + x * x, sxy + x * cr.roll_deg
end
near(r[8].roll_gradient, (5 * sxy - sx * sy) / (5 * sxx - sx * sx), 1e-6, "roll gradient deg/g")
near(r[8].roll_gradient, 3.053 / 3 * 9.80665, 0.3, "roll gradient near roll/AY")
-- geometry: the hardpoints of the front axle as the model has them (Table 2)
local geo = csv("geometry.csv")
local n = { links = 0, struts = 0, hardpoints = 0, ["contact points"] = 0, ["S_H axes"] = 0, ["roll axis S_r"] = 0,
  ["S_H directions"] = 0 }
local N3
for _, row in ipairs(geo) do
  n[row.element] = (n[row.element] or 0) + 1
  if row.element == "hardpoints" and row.corner == "FL" and row.point == "N3" then N3 = row end
  assert(row.corner ~= "RL" and row.corner ~= "RR", "front only")
end
-- (an S_H axis that runs far from the car is an arrow from P towards it, so the
-- chart keeps the car at a size one can read)
assert(n.links == 20 and n.struts == 4 and n["contact points"] == 2 and n["S_H axes"] + n["S_H directions"] == 4 and
  n["roll axis S_r"] == 2 and n.wheels == 2 * 37 and n.body == 24,
  string.format("geometry rows: links %d struts %d contact %d S_H %d S_r %d wheels %d body %d", n.links, n.struts,
    n["contact points"], n["S_H axes"] + n["S_H directions"], n["roll axis S_r"], n.wheels or 0, n.body or 0))
assert(N3 and N3.x_mm == 1401.5 and N3.y_mm == 420 and N3.z_mm == 672, "FL N3 at (1401.5, 420, 672)")
-- the S_H axis of FL: its direction is S_H's (0.7293 -0.6166 0.2965), 3473.92 mm from P: an arrow
-- from P (1360, 770, 0) towards its nearest point
local d = r[15].screw_axes.FL.direction
near(d[1], 0.7293, 5e-5, "S_H FL dir x"); near(d[2], -0.6166, 5e-5, "dir y")
near(d[3], 0.2965, 5e-5, "dir z")
near(r[15].screw_axes.FL.distance_P, 3473.92, 0.01, "S_H FL from P")
assert(r[15].screw_axes.FL.drawn == false, "the FL axis runs outside the car")
local a, b
for _, row in ipairs(geo) do if row.element == "S_H directions" and row.corner == "FL" then
  if a then b = row else a = row end end end
assert(a and a.x_mm == 1360 and a.y_mm == 770 and a.z_mm == 0, "the arrow starts at P")
local q = r[15].screw_axes.FL.nearest_P
local u = { b.x_mm - a.x_mm, b.y_mm - a.y_mm, b.z_mm - a.z_mm }
local w = { q[1] - a.x_mm, q[2] - a.y_mm, q[3] - a.z_mm }
local cosang = (u[1] * w[1] + u[2] * w[2] + u[3] * w[3]) / math.sqrt((u[1]^2 + u[2]^2 + u[3]^2) * (w[1]^2 + w[2]^2 + w[3]^2))
near(cosang, 1, 1e-9, "the arrow points at the axis")
-- the roll axis runs along X at AY 3 (paper example: D_r is a roll only)
local ra = r[15].roll_axis
assert(ra and math.abs(ra.direction[1]) > 0.99, "roll axis along X")
-- plot sweep: the last sweep's rows
local sw = csv("sweep.csv")
assert(#sw == 5 and sw[5].ay == 2, "sweep rows")
near(sw[5].roll_deg, r[17].rows[5].roll_deg, 1e-8, "sweep csv = sweep record")
-- every chart: its CSV holds the rows of its plot record, column by column
for _, i in ipairs({ 2, 4, 6, 8, 15, 18 }) do
  local p, e = r[i], r[i + 1]
  assert(p.chart == e.exported, "plot and export of the same chart")
  local rows, cols = csv(e.file:match("[^/]+$"))
  assert(#rows == #p.rows and #rows > 0, e.exported .. ": plot rows " .. #p.rows .. ", csv rows " .. #rows)
  for k, row in ipairs(p.rows) do
    for _, key in ipairs(cols) do
      local want, got = row[key], rows[k][key]
      if type(want) == "number" then
        near(got, want, 1e-9 * math.max(1, math.abs(want)), e.exported .. " row " .. k .. " " .. key)
      elseif type(want) == "boolean" then -- (a CSV's 1 or 0)
        assert(got == (want and 1 or 0), string.format("%s row %d %s: csv %s, chart %s", e.exported, k, key, tostring(got), tostring(want)))
      else
        assert(got == want, string.format("%s row %d %s: csv %s, chart %s", e.exported, k, key, tostring(got), tostring(want)))
      end
    end
  end
end
LUA

# an SVG chart carries its axis labels with their units, and the key its figure
expect_exit 0 $KS -v $V -e 'corner 3' -e "plot roll to $D/roll.svg" -e "plot gradient 0 7 to $D/gradient.svg size 600x400" \
  -e "plot springs to $D/springs.svg" -e "plot geometry to $D/geometry.svg" -e "plot roll to $D/roll.pdf"
grep -q '<svg' $D/roll.svg || fail "roll.svg is not SVG"
grep -q '>iteration<' $D/roll.svg || fail "roll.svg: no x label 'iteration'"
# (the pitch, far smaller, on a second axis: each axis named by its curve)
grep -q '>roll (deg)<' $D/roll.svg || fail "roll.svg: no y label 'roll (deg)'"
grep -q '>pitch (deg)<' $D/roll.svg || fail "roll.svg: no second y label 'pitch (deg)'"
grep -q 'lateral acceleration AY (m/s^2)' $D/gradient.svg || fail "gradient.svg: no x label with unit"
grep -Eq 'roll gradient [0-9]+\.[0-9]{3} deg/g' $D/gradient.svg || fail "gradient.svg: no roll gradient in deg/g in the key"
grep -q 'width="600"' $D/gradient.svg || fail "gradient.svg: not 600 wide"
grep -q 'virtual-spring length change (mm)' $D/springs.svg || fail "springs.svg: no y label with unit"
for l in 'X (mm)' 'Y (mm)' 'Z (mm)' 'S_H' 'roll axis S_r' 'struts' 'wheels' 'body'; do
  grep -q "$l" $D/geometry.svg || fail "geometry.svg: no '$l'"
done
[ "$(head -c 5 $D/roll.pdf)" = "%PDF-" ] || fail "roll.pdf is not a PDF"

# the terminal: a dumb chart of the requested size comes back in the record
expect_exit 0 $KS -v $V -e 'corner 3' -e 'plot roll to terminal size 70x20'
expect_out_match '^gnuplot terminal +dumb'
expect_out_match '^size \(characters\) +70 +20'
[ "$(out | grep -c 'iteration')" -ge 2 ] || fail "terminal chart has no x label"
out | grep -q "$(printf '\f')" && fail "terminal chart holds gnuplot's form feed"
expect_exit 0 $KS -v $V --json -e 'plot geometry FL to terminal size 90x30'
ks_lua /tmp/ks_out.$$ <<'LUA' || fail "terminal geometry chart"
local j = dofile("tests/json.lua").decode(assert(io.open(arg[1])):read("a"))
assert(j.terminal == "dumb" and j.size[1] == 90 and j.size[2] == 30, "dumb 90x30")
local n = 0; for l in j.text:gmatch("[^\n]+") do n = n + 1; assert(#l <= 90 * 3, "line width") end
assert(n >= 25 and n <= 31, "about 30 lines, got " .. n)
assert(j.text:find("N51") and j.text:find("S_H"), "FL view labels its hardpoints, S_H in the key")
LUA
rm -rf $D
finish
