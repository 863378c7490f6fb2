# sens: each derivative agrees with the central difference of two
# set + solve runs (to 1e-6 relative), for a handful of coordinates, mirrored
# and one-sided; the ranking is the same for steps of 0.25 and 0.5 mm; the
# geometry quantities at the design are wheel geometry's (caster 3.4807 deg, KPI
# 8.4672 deg, scrub 3.229 mm, front roll-centre height 50.16 mm), the wheel
# loads, load transfer and roll stiffness the cornering table's; bad words
# are refused naming them.
. tests/lib.sh
ks_lua "$V" <<'LUA' || fail "sens against set + solve"
local V = arg[1]
local v = kinestat.load(V)
local hp = v:show("hardpoints").hardpoints
local function rel(a, b) return math.abs(a - b) / math.max(math.abs(b), 1e-300) end
local function check(q, side, h, solve)
  local s = v:sens(q, { side = side, step = h, top = 100 })
  assert(s.quantity == q and s.step == h and s.side == side and #s.rows == 84, "the sens record of " .. q)
  local picks = { s.rows[1], s.rows[2], s.rows[5] }
  for _, r in ipairs(s.rows) do
    local who, point = r.point:match("^(%a+)%.(.+)$")
    if point == "N3" and r.axis == "z" and (who == "front" or who == "FL") then picks[#picks + 1] = r end
    if point == "N4" and r.axis == "x" and (who == "rear" or who == "RL") then picks[#picks + 1] = r end
  end
  assert(#picks == 5, "five coordinates")
  for _, r in ipairs(picks) do
    local who, point = r.point:match("^(%a+)%.(.+)$")
    assert((side == "both") == (who == "front" or who == "rear"), "both: an axle; left: a left corner")
    local corner = ({ front = "FL", rear = "RL" })[who] or who
    local xyz = hp[corner][point]
    local k = ({ x = 1, y = 2, z = 3 })[r.axis]
    local function at(d)
      local c, p = v:copy(), { xyz[1], xyz[2], xyz[3] }
      p[k] = p[k] + d
      c:set(who .. "." .. point, p)
      return solve(c)
    end
    local want = (at(h) - at(-h)) / (2 * h)
    assert(r.unit == s.unit, "unit")
    assert(rel(r.derivative, want) <= 1e-6, string.format("%s %s %s: sens %.12g, set + solve %.12g", q, r.point,
      r.axis, r.derivative, want))
  end
  return s
end
local roll = function(c) return c:corner(3).roll_deg end
local s = check("roll", "both", 0.5, roll)
assert(s.unit == "deg/mm" and math.abs(s.value - 3.0526) < 1e-4, "roll 3.0526 deg at AY 3 (cornering table)")
check("roll", "left", 0.5, roll)
check("K_FL", "left", 0.5, function(c) return c:show("corners").corners.FL.K end)
assert(v:sens("K_FL").unit == "N/mm per mm", "the unit of K's derivative")
-- the ranking under step 0.25 and 0.5 mm: the same twenty, in the same order
local a, b = v:sens("roll", { step = 0.25 }), v:sens("roll", { step = 0.5 })
assert(#a.rows == 20 and #b.rows == 20, "top 20 by default")
for i = 1, 20 do
  assert(a.rows[i].point == b.rows[i].point and a.rows[i].axis == b.rows[i].axis,
    string.format("rank %d: %s %s at 0.25 mm, %s %s at 0.5 mm", i, a.rows[i].point, a.rows[i].axis, b.rows[i].point, b.rows[i].axis))
  assert(rel(a.rows[i].derivative, b.rows[i].derivative) < 1e-2, "derivatives of both steps agree")
end
assert(a.rows[1].point == "front.N92" and a.rows[1].axis == "z", "front.N92 z moves the roll most")
-- the geometry quantities at the design (wheel geometry), and the roll gradient and share
local function value(q) return v:sens(q, { top = 1 }).value end
assert(math.abs(value("caster_FL") - 3.4807) < 5e-5, "caster FL")
assert(math.abs(value("kpi_FL") - 8.4672) < 5e-5, "KPI FL")
assert(math.abs(value("scrub_FL") - 3.229) < 5e-4, "scrub FL")
assert(math.abs(value("rc_height_front") - 50.16) < 5e-3, "front roll-centre height")
local lin = v:sens("roll_linear", 3, { top = 1 }).value
assert(math.abs(value("roll_gradient") - lin / 3 * 9.80665) < 1e-9, "roll gradient = linear roll per g")
local share = value("front_roll_share")
assert(share > 0 and share < 100, "front roll share in %")
assert(v:sens("camber_gain_FL").unit == "deg/mm per mm", "camber gain's derivative unit")
-- the wheel loads, load transfer and roll stiffness at AY 3 are the cornering
-- table's (FL 1529.2213 N, front transfer 908.7469 N, front 459.1859 N m/deg),
-- and their derivatives the differences of set + solve runs
local corner3 = function(c) return c:corner(3) end
assert(math.abs(value("wheel_load_FL") - 1529.2213) < 5e-5, "wheel load FL at AY 3")
assert(math.abs(value("wheel_load_RR") - 3322.2851) < 5e-5, "wheel load RR at AY 3")
assert(math.abs(value("load_transfer_front") - 908.7469) < 5e-5, "front lateral load transfer at AY 3")
assert(math.abs(value("load_transfer_rear") - 856.9282) < 5e-5, "rear lateral load transfer at AY 3")
assert(math.abs(value("roll_stiffness_front") - 459.1859) < 5e-5, "front roll stiffness")
assert(math.abs(value("roll_stiffness_rear") - 427.6468) < 5e-5, "rear roll stiffness")
check("wheel_load_FL", "left", 0.5, function(c) return corner3(c).wheel_loads.FL end)
check("load_transfer_front", "both", 0.5, function(c) return corner3(c).axles.front.load_transfer_N end)
check("roll_stiffness_front", "both", 0.5, function(c) return corner3(c).axles.front.roll_stiffness_Nm_per_deg end)
assert(v:sens("roll_stiffness_front").unit == "N m/deg per mm", "roll stiffness's derivative unit")
-- static camber and toe are the wheel centre's and spindle's alone: toe turns
-- by 1 rad per 100 mm (the spindle 100 mm inboard of W) of the spindle's x,
-- 0.572958 deg/mm, camber by as much of its z (W's the opposite)
assert(value("camber_FL") == 0 and value("toe_FL") == 0, "the paper's wheels stand straight")
for q, ax in pairs({ toe_FL = "x", camber_FL = "z" }) do
  local t = v:sens(q, { side = "left", top = 3 })
  local a, b = t.rows[1], t.rows[2]
  -- (the central difference of atan(h / 100) over +-0.5 mm: 8e-6 relative below the tangent's)
  assert(math.abs(math.abs(a.derivative) - 1.8 / math.pi) < 1e-5 and math.abs(a.derivative + b.derivative) < 1e-9 and
    a.axis == ax and b.axis == ax and math.abs(t.rows[3].derivative) < 1e-12,
    string.format("%s: W and the spindle, +-0.5730 deg/mm: %s %s %.9g, %s %s %.9g, then %.3g", q, a.point, a.axis,
      a.derivative, b.point, b.axis, b.derivative, t.rows[3].derivative))
end
LUA
# every quantity's derivative has its unit per mm (1/mm only for a ratio)
expect_exit 1 $KS -v $V -e 'sens none'
qs=$(sed -n 's/.*(accepted: \([^)]*\)).*/\1/p' /tmp/ks_err.$$ | tr -d ',')
[ "$(echo $qs | wc -w)" -ge 52 ] || fail "sens: only $(echo $qs | wc -w) quantities accepted: $qs"
for q in $qs; do
  u=$($KS -v $V -e "sens $q top=1" | sed -n 's/^derivative unit  *//p')
  case $q:$u in
    ratio_*:1/mm) ;;
    *:1/mm|*:) fail "sens $q: the derivative's unit is '$u'" ;;
  esac
done
# keep=parts: each moved corner assembled from its parts, so a tie-rod
# mount's tolerance moves static toe (the central difference of two set
# keep=parts runs, to 1e-9; about the one-sided +0.4402 deg/mm of N7 +1 y
# and -0.3065 of N92 +1 y); keep=points (the default) leaves static toe to
# the wheel's own points (N7 y: 0)
expect_exit 0 $KS -v $V --json -e 'sens toe_FL side=left step=1 keep=parts top=100' -e 'sens toe_FL side=left top=100' \
  -e 'set FL.N7 dy=1 keep=parts' -e 'geometry FL' -e undo -e 'set FL.N7 dy=-1 keep=parts' -e 'geometry FL' -e undo
out > "$T/parts.jsonl"
T=$T ks_lua <<'LUA' || fail "sens keep=parts"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/parts.jsonl")
local p, q = r[1], r[2]
assert(p.keep == "parts" and q.keep == "points" and p.coordinates == 78 and q.coordinates == 84,
  "kept, and the contact point not moved with the parts: " .. p.coordinates)
local function d(s, point, axis)
  for _, row in ipairs(s.rows) do if row.point == point and row.axis == axis then return row.derivative end end
  error(point .. " " .. axis .. " not ranked")
end
local want = (r[4].corners.FL.toe_deg - r[7].corners.FL.toe_deg) / 2
assert(math.abs(d(p, "FL.N7", "y") - want) < 1e-9, string.format("N7 y: %.12f, set keep=parts %.12f", d(p, "FL.N7", "y"), want))
assert(math.abs(d(p, "FL.N7", "y") - 0.4402) < 2e-3, "N7 y about +0.4402 deg/mm")
assert(math.abs(d(p, "FL.N92", "y") + 0.3065) < 2e-3, "N92 y about -0.3065 deg/mm")
assert(math.abs(d(q, "FL.N7", "y")) < 1e-12, "keep=points: N7 y leaves static toe")
LUA
# after a braking case alone (AY 0) the AY quantities are at the default AY
# 3 (the cornering table's roll 3.0526 deg), after corner 5 at its AY, after
# corner 0 at AY 0 (no roll)
expect_exit 0 $KS -v $V --json -e 'brake 5' -e 'sens roll top=1' -e 'corner 5' -e 'sens roll top=1' \
  -e 'corner 0' -e 'sens roll top=1'
out > "$T/ay.jsonl"
T=$T ks_lua <<'LUA' || fail "sens's AY after a braking case"
local r = dofile("tests/rows.lua").lines(os.getenv("T") .. "/ay.jsonl")
assert(r[2].ay == 3 and math.abs(r[2].value - 3.0526) < 5e-5, "after brake 5: AY " .. r[2].ay)
assert(r[4].ay == 5 and math.abs(r[4].value - r[3].roll_deg) < 1e-12, "after corner 5: AY " .. r[4].ay)
assert(r[6].ay == 0 and math.abs(r[6].value) < 1e-12, "after corner 0: AY " .. r[6].ay)
LUA
expect_exit 1 $KS -v $V -e 'sens toe_FL keep=part'
expect_err_match "sens: unknown .*'part'"
# bad words
expect_exit 1 $KS -v $V -e 'sens rol'
expect_err_match "sens: unknown quantity 'rol'; did you mean 'roll'\? \(accepted: roll, pitch, heave, roll_linear, K_FL"
expect_exit 1 $KS -v $V -e 'sens roll side=right'
expect_err_match "sens: unknown side 'right' \(accepted: both, left\)"
expect_exit 1 $KS -v $V -e 'sens roll step=0'
expect_err_match "sens: step must be from 0.0001 to 100, not '0'"
expect_exit 1 $KS -e 'sens roll'
expect_err_match "sens: no vehicle loaded"
finish
