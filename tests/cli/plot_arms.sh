# plot geometry draws a carrier that is itself an arm: the semi-trailing
# arm's pivot axis NA-NB and its outline from each pivot to the wheel centre,
# a three-link's line from its ball joint NA to the wheel centre (with its two
# links); the chart's data (export geometry) holds those segments at the
# hardpoints show hardpoints gives, and a double wishbone has none; the
# chart's key names them. The three-link is Chrono's ThreeLinkIRS imported.
. tests/lib.sh
scratch plot_arms
S=vehicles/semi_trailing.lua
expect_exit 0 $KS -v $S --json -e "export geometry rear $T/semi.csv" -e "export geometry front $T/front.csv" \
  -e 'show hardpoints' -e "import chrono tests/data/chrono/ThreeLinkIRS.json axle=rear" \
  -e "export geometry rear $T/three.csv" -e 'show hardpoints'
out > "$T/out"
T=$T ks_lua <<'LUA' || fail "the arms in plot geometry's data"
local T = os.getenv("T")
local r = dofile("tests/rows.lua").lines(T .. "/out")
assert(#r == 6, "6 records, got " .. #r)
local function csv(name) return dofile("tests/rows.lua").csv(T .. "/" .. name) end
-- the segments of an element: "corner a-b" -> count, each end at the corner's hardpoint
local function segments(rows, element, hp)
  local seg, out = {}, {}
  for _, row in ipairs(rows) do
    if row.element == element then
      local p = hp[row.corner][row.point]
      assert(p and row.x_mm == p[1] and row.y_mm == p[2] and row.z_mm == p[3],
        string.format("%s %s %s at (%s, %s, %s), not the hardpoint", element, row.corner, row.point, row.x_mm, row.y_mm, row.z_mm))
      local s = seg[row.segment] or { corner = row.corner }
      s[#s + 1] = row.point
      seg[row.segment] = s
    end
  end
  for _, s in pairs(seg) do
    assert(#s == 2, element .. ": a segment of " .. #s .. " points")
    table.sort(s)
    local k = s.corner .. " " .. s[1] .. "-" .. s[2]
    out[k] = (out[k] or 0) + 1
  end
  return out
end
local function same(got, want, what)
  for k, n in pairs(want) do assert(got[k] == n, what .. ": no segment " .. k) end
  for k in pairs(got) do assert(want[k], what .. ": a segment " .. k .. " not asked for") end
end
local semi_hp, three_hp = r[3].hardpoints, r[6].hardpoints
same(segments(csv("semi.csv"), "arms", semi_hp), {
  ["RL NA-NB"] = 1, ["RL NA-wheel_center"] = 1, ["RL NB-wheel_center"] = 1,
  ["RR NA-NB"] = 1, ["RR NA-wheel_center"] = 1, ["RR NB-wheel_center"] = 1 }, "semi-trailing arms")
same(segments(csv("semi.csv"), "links", semi_hp), {}, "semi-trailing links")
same(segments(csv("three.csv"), "arms", three_hp), { ["RL NA-wheel_center"] = 1, ["RR NA-wheel_center"] = 1 },
  "three-link arms")
same(segments(csv("three.csv"), "links", three_hp), { ["RL N4-N5"] = 1, ["RL N6-N7"] = 1, ["RR N4-N5"] = 1,
  ["RR N6-N7"] = 1 }, "three-link links")
same(segments(csv("front.csv"), "arms", semi_hp), {}, "the double wishbones")
assert(semi_hp.RL.NA[1] == -720 and semi_hp.RL.NB[2] == 200 and semi_hp.RR.NA[2] == -500, "the saloon's pivots")
LUA

need gnuplot
expect_exit 0 $KS -v $S -e "plot geometry rear to $T/arms.svg"
grep -q '>arms<' "$T/arms.svg" || fail "the chart's key has no 'arms'"
finish
