# The load cases' charts: plot pitch AX0 AX1 [STEP] (pitch and heave
# against AX, the roll too with ay=), plot gg AXMAX AYMAX [STEP] (the
# contour lines of roll and pitch over the g-g grid) and plot forces CORNER
# ay|ax FROM TO [STEP] (a corner's link and spring forces against AY or AX,
# each row the forces record after the single solve, the spring the load
# case's own).  Their data (export,
# the plot record) hold the single solves' figures (the paper's vehicle,
# lateral forces through the links, bias 0.6: brake 5 pitch 1.0730 deg,
# heave -6.471 mm; accel 3 -0.6681 deg, +7.202 mm; corner 3 ax=-4 roll
# 2.6395 deg, pitch 0.8839 deg); the pitch gradients are the least-squares
# slopes of the single solves, computed here; the files are whole PNG and
# SVG; the text charts at 80x24 say the sign conventions in their keys.
. tests/lib.sh
need gnuplot
scratch plot_loadcase
expect_exit 0 $KS -v $V --json -e "plot pitch -5 3 1 model=linkage to $T/pitch.png size 640x480" \
  -e "export pitch -5 3 1 model=linkage $T/pitch.csv" -e "export pitch -4 0 2 ay=3 model=linkage $T/pitch3.csv" \
  -e "plot gg 5 5 1 model=linkage to $T/gg.svg" -e "export gg 5 5 1 model=linkage $T/gg.csv" \
  -e 'plot pitch -5 3 1 model=linkage to terminal size 80x24' -e 'plot gg 5 5 1 model=linkage to terminal size 80x24' \
  -e 'plot pitch 0 -2 brakes=inboard bias=0.7 to terminal'
out > $T/plot.jsonl
set -- -v $V --json
for d in 5 4 3 2 1; do set -- "$@" -e "brake $d model=linkage"; done
for a in 0 1 2 3; do set -- "$@" -e "accel $a model=linkage"; done
set -- "$@" -e 'corner 3 ax=-4 model=linkage' -e 'corner 3 ax=-2 model=linkage' -e 'corner 3 model=linkage' \
  -e 'corner 4 ax=5 model=linkage' -e 'corner -2 ax=-1 model=linkage' -e 'brake 2 brakes=inboard bias=0.7'
expect_exit 0 $KS "$@"
out > $T/single.jsonl
# the PNG: its signature and the size asked for; the SVG whole
sig=$(od -An -tu1 -N8 $T/pitch.png | tr -s ' ' | sed 's/^ //;s/ $//')
[ "$sig" = "137 80 78 71 13 10 26 10" ] || fail "pitch.png is no PNG"
set -- $(od -An -tu1 -j16 -N8 $T/pitch.png)
[ "$(( ($3 << 8) | $4 )) $(( ($7 << 8) | $8 ))" = "640 480" ] || fail "pitch.png is not 640x480"
tail -c 200 $T/gg.svg | grep -q '</svg>' || fail "gg.svg is not whole"
T=$T ks_lua <<'LUA' || fail "the charts' data do not hold the single solves"
local t, T = dofile("tests/rows.lua"), os.getenv("T")
local r, s, near = t.lines(T .. "/plot.jsonl"), t.lines(T .. "/single.jsonl"), t.near
assert(#r == 8 and #s == 15, "JSON lines: " .. #r .. " and " .. #s)
local function csv(name) local rows, head = t.csv(T .. "/" .. name); return rows, table.concat(head, ",") end
-- plot pitch: the record's rows and the CSV are the single solves at each AX
local p, pc, head = r[1], csv("pitch.csv")
assert(p.chart == "pitch" and p.x == "ax" and p.model == "linkage" and p.load.brake_bias == 0.6, "plot pitch's record")
assert(p.output == T .. "/pitch.png" and (p.terminal == "pngcairo" or p.terminal == "png"), "written to the PNG")
assert(head == "ax,pitch_deg,heave_mm", "pitch.csv header " .. head)
assert(#p.rows == 9 and #pc == 9, "nine AX")
for i = 1, 9 do
  local one = s[i]
  assert(one.converged and one.ax == i - 6, "single solve " .. i)
  near(p.rows[i].ax, i - 6, 0, "AX of row " .. i)
  near(p.rows[i].pitch_deg, one.pitch_deg, 1e-9, "pitch at AX " .. one.ax)
  near(p.rows[i].heave_mm, one.heave_mm, 1e-9, "heave at AX " .. one.ax)
  near(pc[i].pitch_deg, one.pitch_deg, 1e-8, "CSV pitch at AX " .. one.ax)
  near(pc[i].heave_mm, one.heave_mm, 1e-8, "CSV heave at AX " .. one.ax)
end
near(pc[1].pitch_deg, 1.0730, 6e-5, "brake 5 pitch"); near(pc[1].heave_mm, -6.471, 6e-4, "brake 5 heave")
near(pc[9].pitch_deg, -0.6681, 6e-5, "accel 3 pitch"); near(pc[9].heave_mm, 7.202, 6e-4, "accel 3 heave")
assert(p.rows[1].roll_deg == nil, "no roll column without ay=")
-- the pitch gradients: least squares of pitch against AX/g (g = 9.80665) of the single solves, AX <= 0 and AX >= 0
local function lsq(from, to)
  local n, sx, sy, sxx, sxy = 0, 0, 0, 0, 0
  for i = from, to do
    local x, y = s[i].ax / 9.80665, s[i].pitch_deg
    n, sx, sy, sxx, sxy = n + 1, sx + x, sy + y, sxx + x * x, sxy + x * y
  end
  return (n * sxy - sx * sy) / (n * sxx - sx * sx)
end
near(p.pitch_gradient_braking, lsq(1, 6), 1e-9, "pitch gradient in braking")
near(p.pitch_gradient_traction, lsq(6, 9), 1e-9, "pitch gradient in traction")
assert(p.pitch_gradient_braking < -2 and p.pitch_gradient_traction < -2, "nose down braking, up accelerating: about 2 deg/g")
-- with ay=3: the roll beside, corner 3 ax=-4 (2.6395, 0.8839), ax=-2, ax=0
local p3, head3 = csv("pitch3.csv")
assert(head3 == "ax,roll_deg,pitch_deg,heave_mm", "pitch3.csv header " .. head3)
near(p3[1].roll_deg, 2.6395, 6e-5, "corner 3 ax=-4 roll"); near(p3[1].pitch_deg, 0.8839, 6e-5, "corner 3 ax=-4 pitch")
for i, k in ipairs({ 10, 11, 12 }) do
  near(p3[i].roll_deg, s[k].roll_deg, 1e-8, "ay=3 roll " .. i); near(p3[i].pitch_deg, s[k].pitch_deg, 1e-8, "ay=3 pitch " .. i)
  near(p3[i].heave_mm, s[k].heave_mm, 1e-8, "ay=3 heave " .. i)
end
-- plot gg: the grid of AX (outer) and AY from -5 to 5 by 1, each point the single solve
local g, gc, ghead = r[4], csv("gg.csv")
assert(g.chart == "gg" and g.x == "ay" and g.y == "ax" and g.output == T .. "/gg.svg" and g.terminal == "svg", "plot gg's record")
assert(ghead == "ax,ay,roll_deg,pitch_deg", "gg.csv header " .. ghead)
assert(#gc == 121 and #g.rows == 121, "11 by 11 points")
local function at(ax, ay) local row = gc[(ax + 5) * 11 + ay + 6]; assert(row.ax == ax and row.ay == ay, "grid order"); return row end
local function same(row, one, what)
  near(row.roll_deg, one.roll_deg, 1e-8, what .. " roll"); near(row.pitch_deg, one.pitch_deg, 1e-8, what .. " pitch")
end
same(at(-4, 3), s[10], "AX -4, AY 3"); same(at(-2, 3), s[11], "AX -2, AY 3"); same(at(0, 3), s[12], "AX 0, AY 3")
same(at(5, 4), s[13], "AX 5, AY 4"); same(at(-1, -2), s[14], "AX -1, AY -2")
same(at(-5, 0), s[1], "brake 5"); same(at(3, 0), s[9], "accel 3")
near(at(-4, 3).roll_deg, 2.6395, 6e-5, "corner 3 ax=-4 roll"); near(at(-4, 3).pitch_deg, 0.8839, 6e-5, "corner 3 ax=-4 pitch")
-- a right turn mirrors a left one: roll changes sign, pitch stays
for ax = -5, 5 do for ay = 1, 5 do
  near(at(ax, -ay).roll_deg, -at(ax, ay).roll_deg, 1e-9, "roll mirrored at AX " .. ax .. ", AY " .. ay)
  near(at(ax, -ay).pitch_deg, at(ax, ay).pitch_deg, 1e-9, "pitch mirrored at AX " .. ax .. ", AY " .. ay)
end end
for i, row in ipairs(g.rows) do near(row.roll_deg, gc[i].roll_deg, 1e-8, "plot record row " .. i) end
-- the text charts at 80x24: the signs in the key, the gradients, the contour values
local tp, tg = r[6], r[7]
assert(tp.size[1] == 80 and tp.size[2] == 24 and tg.size[1] == 80 and tg.size[2] == 24, "80x24")
local function has(t, s, what) assert(t.text:find(s, 1, true), what .. ": no '" .. s .. "' in\n" .. t.text) end
has(tp, "pitch, > 0 nose down (deg)", "plot pitch's key"); has(tp, "heave, > 0 up (mm)", "plot pitch's key")
has(tp, string.format("pitch gradient braking %.3f deg/g, traction %.3f deg/g", p.pitch_gradient_braking,
  p.pitch_gradient_traction), "plot pitch's gradients")
has(tg, "roll (deg; > 0 right-hand about +X: a left turn rolls the body to the right)", "plot gg's key")
has(tg, "pitch (deg; > 0 nose down)", "plot gg's key")
for _, v in ipairs({ "-4", "-2", "2", "4", "-0.5", "0.5" }) do
  assert(tg.text:find("[#*]" .. v:gsub("%.", "%%.") .. "[#*]"), "plot gg: no contour value " .. v .. " on a line in\n" .. tg.text)
end
local n = 0
for _ in tg.text:gmatch("\n") do n = n + 1 end
assert(n <= 25, "the text chart holds " .. n .. " rows")
-- downwards, with the brakes and bias of the options: brake 2 inboard, bias 0.7
local d = r[8]
assert(d.load.brakes.front == "inboard" and d.load.brake_bias == 0.7 and #d.rows == 5 and d.rows[5].ax == -2, "plot pitch 0 -2 with options")
near(d.rows[5].pitch_deg, s[15].pitch_deg, 1e-9, "brake 2 inboard bias 0.7")
assert(d.pitch_gradient_traction == nil, "no traction gradient from AX 0 alone")
LUA
# plot forces CORNER ay|ax FROM TO [STEP]: each row the forces of the single
# solve (forces after corner, brake, accel), the spring the load case's own
expect_exit 0 $KS -v $V --json -e "export forces FL ay 0 5 1 model=linkage $T/fl.csv" \
  -e "export forces RL ax -5 3 2 model=linkage $T/rl.csv" -e "export forces FR ax -4 -4 1 ay=3 model=linkage $T/fr.csv" \
  -e 'plot forces RL ax -5 3 2 model=linkage to terminal size 80x24' -e "plot forces FL ay 0 3 to $T/forces.png" \
  -e 'plot forces RR ay -3 3 3 ax=-2 model=linkage to terminal'
out > $T/forces.jsonl
set -- -v $V --json
for ay in 0 1 2 3 4 5; do set -- "$@" -e "corner $ay model=linkage" -e forces; done
for c in 'brake 5' 'brake 3' 'brake 1' 'accel 1' 'accel 3' 'corner 3 ax=-4' 'corner -3 ax=-2' 'corner 3 ax=-2'; do
  set -- "$@" -e "$c model=linkage" -e forces
done
expect_exit 0 $KS "$@"
out > $T/forces_single.jsonl
T=$T ks_lua <<'LUA' || fail "plot forces' data are not the single solves' forces"
local t, T = dofile("tests/rows.lua"), os.getenv("T")
local r, s, near = t.lines(T .. "/forces.jsonl"), t.lines(T .. "/forces_single.jsonl"), t.near
assert(#r == 6 and #s == 28, "JSON lines: " .. #r .. " and " .. #s)
-- row's links and spring against the forces record of corner c (and the load case's own spring)
local function same(row, case, f, c, what)
  local o = f.corners[c]
  local n = 0
  for link, v in pairs(o.links) do
    near(row[link .. "_N"], v.force_N, 1e-8 * math.max(1, math.abs(v.force_N)), what .. " " .. link); n = n + 1
  end
  for k in pairs(row) do assert(k == "ay" or k == "ax" or k == "spring_N" or o.links[k:gsub("_N$", "")], what .. ": column " .. k) end
  near(row.spring_N, o.spring.force_N, 1e-8 * math.max(1, math.abs(o.spring.force_N)), what .. " spring")
  near(row.spring_N, case.springs[c].force_N, 1e-6, what .. " spring = the load case's")
  return n
end
local fl, head = t.csv(T .. "/fl.csv")
assert(table.concat(head, ",") == "ay,N4-N51_N,N4-N52_N,N8-N91_N,N8-N92_N,N6-N7_N,spring_N", "fl.csv " .. table.concat(head, ","))
assert(#fl == 6, "six AY")
for i = 1, 6 do
  assert(fl[i].ay == i - 1, "AY of row " .. i)
  assert(same(fl[i], s[2 * i - 1], s[2 * i], "FL", "FL at AY " .. i - 1) == 5, "five links")
end
local rl, rhead = t.csv(T .. "/rl.csv")
assert(table.concat(rhead, ",") == "ax,N4-N5_N,N6-N7_N,N8-N9_N,N10-N11_N,N12-N13_N,spring_N", "rl.csv " .. table.concat(rhead, ","))
for i = 1, 5 do
  assert(rl[i].ax == 2 * i - 7, "AX of row " .. i)
  same(rl[i], s[11 + 2 * i], s[12 + 2 * i], "RL", "RL at AX " .. rl[i].ax)
end
near(rl[1].spring_N, -464.78, 6e-3, "brake 5: the RL spring")
local fr = t.csv(T .. "/fr.csv")
assert(#fr == 1 and fr[1].ax == -4, "FR at AX -4, AY 3")
same(fr[1], s[23], s[24], "FR", "FR at corner 3 ax=-4")
near(fr[1].spring_N, 1608.89, 6e-3, "corner 3 ax=-4: the FR spring")
-- the plot records: where, what, and the signs in the title
local tx, png, rr = r[4], r[5], r[6]
assert(tx.chart == "forces" and tx.corner == "RL" and tx.x == "ax" and tx.ay == 0 and tx.size[1] == 80, "plot forces RL ax")
assert(tx.title:find("links (tension > 0) and the spring (compression > 0) of RL", 1, true), "the signs in the title: " .. tx.title)
for _, k in ipairs({ "N4-N5 (N)", "N12-N13 (N)", "spring (N)", "(tension > 0)" }) do
  assert(tx.text:find(k, 1, true), "plot forces' text chart has no '" .. k .. "':\n" .. tx.text)
end
assert(png.output == T .. "/forces.png" and png.model == "paper" and png.note:find("whole tyre force", 1, true), "model=paper's note")
assert(rr.x == "ay" and rr.ax == -2 and #rr.rows == 3, "plot forces RR ay at AX -2")
same(rr.rows[1], s[25], s[26], "RR", "RR at corner -3 ax=-2"); same(rr.rows[3], s[27], s[28], "RR", "RR at corner 3 ax=-2")
LUA
# bad input: said, exit 1, nothing drawn
expect_refused '^kinestat: plot gg: AXMAX and AYMAX must be > 0' -e 'plot gg 0 5'
expect_refused "^kinestat: plot gg: AYMAX \(m/s\^2\) must be from 0 to 100, not '-1'" -e 'plot gg 5 -1'
expect_refused '^kinestat: export gg: STEP 8 leaves one value of AX or AY: no grid' -e "export gg 5 3 8 $T/x.csv"
expect_refused '^kinestat: plot gg: STEP must be > 0' -e 'plot gg 5 5 -1'
expect_refused '^kinestat: plot gg: 201 AX by 201 AY is 40401 steps; at most 10001' -e 'plot gg 5 5 0.05'
expect_refused "^kinestat: plot pitch: bias must be from 0 to 1, not '2'" -e 'plot pitch -5 0 bias=2'
expect_refused '^kinestat: export pitch: STEP must not be zero' -e "export pitch -5 0 0 $T/x.csv"
expect_refused '^kinestat: plot forces: ay= is the acceleration swept \(FROM \.\. TO\); ax= sets the other one' -e 'plot forces FL ay 0 3 ay=1'
expect_refused '^kinestat: export forces: ax= is the acceleration swept \(FROM \.\. TO\); ay= sets the other one' -e "export forces FL ax 0 3 ax=1 $T/x.csv"
expect_refused "^kinestat: plot forces: unknown corner 'front' \(accepted: FL, FR, RL, RR\)" -e 'plot forces front ay 0 3'
expect_refused "^kinestat: plot forces: unknown acceleration 'az' \(accepted: ay, ax\)" -e 'plot forces FL az 0 3'
[ -e $T/x.csv ] && fail "a failed export wrote its file"
finish
