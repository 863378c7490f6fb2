#!/bin/sh
# tests/cli/plot_screw.sh - plot screw CORNER: the lines it draws are the
# constraint wrenches show screw gives, and its screw axis is S_H.  Checked
# here with the test's own arithmetic on the data (export screw, the rows
# plot draws): each line s1..s5 runs through the points show screw names
# along its direction; a link's line passes through both joints of the
# link (show hardpoints) and is parallel to it; every line drawn, as the
# wrench [d; q x d], is reciprocal to show screw's S_H = [v; w]
# (d.v + (q x d).w = 0); the pitch is w.v / w.w, the axis's point nearest
# P is the foot of the perpendicular from P, and what is drawn of S_H is
# parallel to w (and on the axis where it runs through the corner).  For
# a double wishbone (the paper's FL: h = 1071.08 mm/rad), a MacPherson
# strut's tube and a semi-trailing arm's revolute joint (its couples have
# no line).  Then the chart as PNG, SVG and in the terminal.  plot screw
# did not exist.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch plot_screw

check() { # check VEHICLE CORNER
  expect_exit 0 "$KS" -v "$1" --json -e "show screw $2" -e 'show hardpoints' -e "export screw $2 $T/$2.csv"
  out > "$T/$2.json"
  C=$2 T=$T "$KS" -s /dev/stdin <<'LUA' || fail "plot screw $2 of $1: the data"
local rows = dofile("tests/rows.lua")
local T, C = os.getenv("T"), os.getenv("C")
local rec = rows.lines(T .. "/" .. C .. ".json")
local screw, hp = rec[1], rec[2].hardpoints[C]
local data = rows.csv(T .. "/" .. C .. ".csv")
local function sub(a, b) return { a[1] - b[1], a[2] - b[2], a[3] - b[3] } end
local function dot(a, b) return a[1] * b[1] + a[2] * b[2] + a[3] * b[3] end
local function cross(a, b) return { a[2] * b[3] - a[3] * b[2], a[3] * b[1] - a[1] * b[3], a[1] * b[2] - a[2] * b[1] } end
local function norm(a) return math.sqrt(dot(a, a)) end
local function off_line(q, p, d) return norm(cross(sub(q, p), d)) / norm(d) end -- distance of q from the line p + t d
local function at(row) return { row.x_mm, row.y_mm, row.z_mm } end
local seg = {}
for _, row in ipairs(data) do
  assert(row.corner == C, "a row of another corner")
  seg[row.element] = seg[row.element] or {}
  table.insert(seg[row.element], row)
end
local v, w = { table.unpack(screw.SH.v) }, { table.unpack(screw.SH.w) }
local drawn = 0
for k = 1, 5 do
  local wr = screw.wrenches[tostring(k)]
  local s = seg["s" .. k]
  if norm(wr.direction) < 1e-9 then
    assert(not s, "s" .. k .. " is a couple: no line")
  else
    drawn = drawn + 1
    assert(s and #s == 2, "s" .. k .. ": a segment of two rows")
    local e0, e1 = at(s[1]), at(s[2])
    local d = sub(e1, e0)
    -- on show screw's line of the wrench, through its point along its direction
    for _, e in ipairs({ e0, e1 }) do
      local o = off_line(e, wr.through, wr.direction)
      assert(o < 1e-5, string.format("s%d: an end %.3g mm off the wrench's line", k, o))
    end
    -- a link's line: through both its joints, parallel to the link
    local a, b = wr.link:match("^(N%w+)%-(N%w+)$")
    if a and (wr.chain == "arm" or wr.chain == "rod") then
      for _, q in ipairs({ a, b }) do
        local o = off_line(hp[q], e0, d)
        assert(o < 1e-5, string.format("s%d: joint %s %.3g mm off the line drawn", k, q, o))
      end
      local l = sub(hp[b], hp[a])
      assert(norm(cross(d, l)) / (norm(d) * norm(l)) < 1e-9, "s" .. k .. ": not parallel to " .. wr.link)
      assert(norm(d) > norm(l), "s" .. k .. ": drawn past both joints")
    end
    -- the line as a wrench [d; q x d] is reciprocal to S_H = [v; w]
    local u = { d[1] / norm(d), d[2] / norm(d), d[3] / norm(d) }
    local rec_kh = dot(u, v) + dot(cross(e0, u), w)
    assert(math.abs(rec_kh) < 1e-6 * norm(v), string.format("s%d . S_H = %.3g", k, rec_kh))
    assert(s[2].point == "s" .. k, "s" .. k .. " is labelled at its end")
  end
end
assert(drawn >= 3, "lines drawn: " .. drawn)
-- every joint named is a hardpoint
for _, row in ipairs(seg.joints) do
  assert(norm(sub(at(row), hp[row.point])) < 1e-6, "joint " .. row.point .. " is not its hardpoint")
end
-- the axis: pitch w.v / w.w, the foot of the perpendicular from P
local ww = dot(w, w)
local h = dot(w, v) / ww
local r0 = cross(w, v); r0 = { r0[1] / ww, r0[2] / ww, r0[3] / ww } -- the axis's point nearest O
local P = hp.contact
local t = dot(sub(P, r0), w) / ww
local foot = { r0[1] + t * w[1], r0[2] + t * w[2], r0[3] + t * w[3] }
assert(math.abs(screw.SH.pitch - h) < 1e-9 * math.max(1, math.abs(h)), "pitch")
assert(norm(sub(screw.SH.nearest_P, foot)) < 1e-6, "show screw's point nearest P")
local plot = rec[3] -- export's record
assert(plot.rows == #data, "export's rows")
local axis = seg["S_H"] or seg["S_H direction"]
assert(axis and #axis == 2, "S_H drawn")
local ad = sub(at(axis[2]), at(axis[1]))
assert(norm(cross(ad, w)) / (norm(ad) * math.sqrt(ww)) < 1e-9, "S_H drawn parallel to w")
local label = string.format("S_H h = %.2f mm/rad", h)
assert(axis[1].point == label or axis[2].point == label, "the pitch's label: " .. axis[1].point .. axis[2].point)
if seg["S_H"] then -- through the corner: on the axis, and the way from P ends at the foot
  for _, r in ipairs(axis) do assert(off_line(at(r), foot, w) < 1e-5, "S_H drawn off the axis") end
  assert(norm(sub(at(seg["P to S_H"][2]), foot)) < 1e-5, "P to S_H ends at the foot")
else -- far: the arrow from P points at the foot
  local tw = seg["towards S_H"]
  assert(norm(sub(at(tw[1]), P)) < 1e-6, "the arrow starts at P")
  assert(off_line(at(tw[2]), P, sub(foot, P)) < 1e-5, "the arrow points at the axis's point nearest P")
  assert(tw[2].point == string.format("S_H %.0f mm away", norm(sub(foot, P))), "its label: " .. tw[2].point)
end
print(C, h, drawn)
LUA
}
check "$V" FL
[ "$(sed -n 1p "$T/FL.json" | grep -o '"pitch":1071\.08[0-9]*' | cut -c9-15)" = 1071.08 ] ||
  fail "the paper's FL: pitch $(grep -o '"pitch":[0-9.]*' "$T/FL.json" | head -1)"
# the teaching guide's figure (man/figures/screw.png, by make charts) is current
cmp -s "$T/FL.csv" man/figures/screw.csv || fail "man/figures/screw.png is stale: run make charts"
check vehicles/macpherson.lua FR
check vehicles/semi_trailing.lua RL
# the corner is named: refused without one, or with a wrong one, and nothing written
expect_refused 'usage: export screw FL\|FR\|RL\|RR FILE\.csv' -e "export screw $T/x.csv"
expect_refused "'FX'" -e "export screw FX $T/x.csv"
[ -e "$T/x.csv" ] && fail "a refused export wrote its file"

need gnuplot
expect_exit 0 "$KS" -v "$V" --json -e "plot screw FL to $T/fl.png size 900x700" -e "plot screw FL to $T/fl.svg" \
  -e 'plot screw FL to terminal size 100x40' -e "plot screw RL view=front to $T/rl.svg"
out > "$T/plots"
sig=$(od -An -tu1 -N8 "$T/fl.png" | tr -s ' ' | sed 's/^ //;s/ $//')
[ "$sig" = "137 80 78 71 13 10 26 10" ] || fail "fl.png is not a PNG"
set -- $(od -An -tu1 -j16 -N8 "$T/fl.png")
[ "$(( ($1 << 24) | ($2 << 16) | ($3 << 8) | $4 )) $(( ($5 << 24) | ($6 << 16) | ($7 << 8) | $8 ))" = "900 700" ] ||
  fail "fl.png is not 900x700"
for l in 's1 N4-N51' 's2 N4-N52' 's3 N8-N91' 's4 N8-N92' 's5 N6-N7' 'joints' 'contact point P' \
  'h = 1071.08 mm/rad' 'mm away' '>N51<' '>N7<' 'X (mm)' 'Z (mm)'; do
  grep -q "$l" "$T/fl.svg" || fail "fl.svg: no '$l'"
done
T=$T ks_lua <<'LUA' || fail "plot screw in the terminal"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/plots")
assert(#r == 4, "4 records")
local j = r[3]
assert(j.terminal == "dumb" and j.size[1] == 100 and j.size[2] == 40, "dumb 100x40")
local n = 0
for l in j.text:gmatch("[^\n]+") do n = n + 1; assert(#l <= 100, "a line wider than 100") end
assert(n >= 35 and n <= 41, "about 40 lines, got " .. n)
for _, s in ipairs({ "s3 N8-N91", "N51", "N92", "S_H", "1071.08" }) do
  assert(j.text:find(s, 1, true), "the terminal chart has no " .. s)
end
assert(r[1].chart == "screw" and r[1].corner == "FL" and r[4].view == "front", "the records")
LUA
finish
