# The studies on a semi-trailing-arm rear (vehicles/semi_trailing.lua):
# doe over the arm's two pivots (keep=points: the design's points, as set moves them) gives at each variant the K_RL, ratio_RL and
# camber_gain_RL of set + show corners / geometry at that point; sens of
# K_RL agrees with the central difference of set + show corners for the
# pivots' and the spring seat's coordinates, mirrored and one-sided.
. tests/lib.sh
scratch trailing_studies
S=vehicles/semi_trailing.lua
expect_exit 0 $KS -v $S --json -e 'doe rear.NA.z 315 335 10 rear.NB.x -840 -820 20 quantities=K_RL,ratio_RL,camber_gain_RL keep=points'
out > $T/doe.jsonl
set -- -v $S --json
for z in 315 325 335; do for x in -840 -820; do
  set -- "$@" -e "set rear.NA -720 500 $z" -e "set rear.NB $x 200 333" -e 'show corners' -e 'geometry RL'
done; done
expect_exit 0 $KS "$@"
out > $T/set.jsonl
D=$T ks_lua <<'LUA' || fail "doe on the semi-trailing rear against set + show corners"
local json = dofile("tests/json.lua")
local function lines(f) local r = {} for l in io.lines(os.getenv("D") .. "/" .. f) do r[#r + 1] = json.decode(l) end return r end
local doe, set = lines("doe.jsonl")[1], lines("set.jsonl")
assert(doe.variants == 6 and #doe.rows == 6 and doe.failed == 0, "6 variants solved")
local moved = 0
for i, row in ipairs(doe.rows) do
  local c, g = set[4 * i - 1].corners.RL, set[4 * i].corners.RL
  assert(row.rear_NA_z_mm == 315 + 10 * ((i - 1) // 2) and row.rear_NB_x_mm == (i % 2 == 1 and -840 or -820),
    "the factors' values, the last fastest")
  assert(math.abs(row.K_RL_N_per_mm - c.K) < 1e-9, string.format("variant %d: K_RL %.9g, set + show corners %.9g",
    i, row.K_RL_N_per_mm, c.K))
  assert(math.abs(row.ratio_RL - c.motion_ratio) < 1e-12, "variant " .. i .. ": ratio_RL")
  assert(math.abs(row.camber_gain_RL_deg_per_mm - g.camber_gain_deg_per_mm) < 1e-12, "variant " .. i .. ": camber gain")
  if i > 1 and math.abs(row.K_RL_N_per_mm - doe.rows[1].K_RL_N_per_mm) > 0.1 then moved = moved + 1 end
end
assert(moved >= 4, "the pivots move K_RL")
assert(math.abs(doe.rows[1].K_RL_N_per_mm - 29.2928) < 1e-4 and math.abs(doe.rows[6].K_RL_N_per_mm - 30.4455) < 1e-4,
  "K_RL 29.2928 at NA.z 315, NB.x -840; 30.4455 at 335, -820")
LUA

ks_lua "$S" <<'LUA' || fail "sens K_RL on the semi-trailing rear against set + show corners"
local v = kinestat.load(arg[1])
local hp = v:show("hardpoints").hardpoints
local K = function(c) return c:show("corners").corners.RL.K end
for _, side in ipairs({ "both", "left" }) do
  local s = v:sens("K_RL", { side = side, step = 0.5, top = 100 })
  assert(s.unit == "N/mm per mm" and math.abs(s.value - K(v)) < 1e-12, "K_RL now")
  local who, n = side == "both" and "rear" or "RL", 0
  for _, r in ipairs(s.rows) do
    local point = r.point:match("^" .. who .. "%.(.+)$")
    if point == "NA" or point == "NB" or point == "N1" then
      local xyz, k = hp.RL[point], ({ x = 1, y = 2, z = 3 })[r.axis]
      local function at(d)
        local c, p = v:copy(), { xyz[1], xyz[2], xyz[3] }
        p[k] = p[k] + d
        c:set(who .. "." .. point, p)
        return K(c)
      end
      local want = (at(0.5) - at(-0.5)) / 1.0
      assert(math.abs(r.derivative - want) <= 1e-6 * math.max(math.abs(want), 1e-3),
        string.format("%s %s %s: sens %.12g, set + show corners %.12g", side, r.point, r.axis, r.derivative, want))
      n = n + 1
    end
  end
  assert(n == 9, side .. ": the two pivots' and the spring seat's nine coordinates, got " .. n)
end
LUA
finish
