# sweep: `sweep front.N3 z 600 750 10` matches set + analyze at each step,
# `sweep ay` matches corner at each AY, and the model is left as it was
# (paper example: K FL 22.187 N/mm in the design position)
. tests/lib.sh
D=build/tests/out/sweep.$$
mkdir -p $D
# the what-if sweep, and the model before and after it
expect_exit 0 $KS -v $V --json -e 'show hardpoints' -e 'sweep front.N3 z 600 750 10' -e 'show hardpoints' \
  -e 'sweep FL.N51 y 400 440 20 ay=4' -e 'corner 2' -e 'sweep rear.N3 x -1500 -1400 50' \
  -e 'sweep front.N3 z 672 672 1 corner ay=3' -e 'corner 3'
out > $D/sweep.jsonl
# set + analyze at each step, in one session (each set is absolute)
set -- -v $V --json
z=600
while [ $z -le 750 ]; do set -- "$@" -e "set front.N3 1401.5 420 $z" -e 'analyze 3'; z=$((z + 10)); done
expect_exit 0 $KS "$@"
out > $D/set.jsonl
expect_exit 0 $KS -v $V --json -e 'analyze 3' -e 'set FL.N51 1294 400 666' -e 'analyze 4' -e 'set FL.N51 1294 440 666' \
  -e 'analyze 4' -e 'analyze 2'
out > $D/other.jsonl
D=$D ks_lua <<'LUA' || fail "sweep rows differ from set + analyze"
local json = dofile("tests/json.lua")
local D = os.getenv("D")
local function lines(f) local r = {} for l in io.lines(D .. "/" .. f) do r[#r + 1] = json.decode(l) end return r end
local r, set, other = lines("sweep.jsonl"), lines("set.jsonl"), lines("other.jsonl")
local function near(a, b, t, what) assert(type(a) == "number" and math.abs(a - b) <= t,
  string.format("%s = %s, want %.10g", what, tostring(a), b)) end
local sw = r[2]
assert(sw.sweep == "point" and sw.point == "front.N3" and sw.axis == "z" and sw.x == "z_mm", "sweep record")
assert(sw.ay == 3, "current AY without a corner: 3 m/s^2, got " .. tostring(sw.ay))
assert(#sw.rows == 16 and #set == 32, "16 steps")
for i, row in ipairs(sw.rows) do
  local a = set[2 * i]
  near(row.z_mm, 590 + 10 * i, 0, "z")
  for _, c in ipairs({ "FL", "FR" }) do
    near(row["K_" .. c .. "_N_per_mm"], a.corners[c].K, 1e-9, "K " .. c .. " at z " .. row.z_mm)
    near(row["ratio_" .. c], a.corners[c].motion_ratio, 1e-12, "ratio " .. c .. " at z " .. row.z_mm)
  end
  near(row.roll_deg, a.roll_deg, 1e-9, "roll at z " .. row.z_mm)
  near(row.pitch_deg, a.pitch_deg, 1e-9, "pitch at z " .. row.z_mm)
  assert(row.K_RL_N_per_mm == nil, "only the swept axle's corners")
end
assert(sw.rows[1].K_FL_N_per_mm < 22.187 and sw.rows[16].K_FL_N_per_mm > 22.187, "K rises with N3 z through the design")
-- the model is exactly as it was
local before, after = io.open(D .. "/sweep.jsonl"):read("l"), nil
do local f = io.open(D .. "/sweep.jsonl"); f:read("l"); f:read("l"); after = f:read("l"); f:close() end
assert(before == after, "show hardpoints differs after the sweep")
-- a corner point, with ay=: only FL, the roll at AY 4
local n51 = r[4]
assert(n51.ay == 4 and #n51.rows == 3 and n51.x == "y_mm", "FL.N51 sweep")
near(n51.rows[1].K_FL_N_per_mm, other[3].corners.FL.K, 1e-9, "K FL at N51 y 400")
near(n51.rows[3].K_FL_N_per_mm, other[5].corners.FL.K, 1e-9, "K FL at N51 y 440")
near(n51.rows[3].roll_deg, other[5].roll_deg, 1e-9, "roll at AY 4")
assert(n51.rows[1].K_FR_N_per_mm == nil, "a corner sweep moves that corner only")
-- after corner 2 the current AY is 2; the design x of rear.N3 lies in the sweep
local rr = r[6]
assert(rr.ay == 2 and #rr.rows == 3 and rr.rows[1].x_mm == -1500, "rear.N3 x sweep at the last corner's AY")
-- corner: the equilibrium roll beside the linear one; at the design z it is corner's (cornering table)
local eq = r[7]
near(eq.rows[1].roll_eq_deg, r[8].roll_deg, 1e-9, "equilibrium roll = corner 3")
near(eq.rows[1].roll_eq_deg, 3.053, 0.001, "cornering table roll")
near(eq.rows[1].roll_deg, other[1].roll_deg, 1e-9, "linear roll = analyze 3")
near(eq.rows[1].K_FL_N_per_mm, 22.187, 0.001, "paper example K FL")
LUA

# sweep ay: roll, pitch, heave and the strut forces equal corner at each AY
expect_exit 0 $KS -v $V --json -e 'sweep ay 0 3 1' -e 'corner 0' -e 'corner 1' -e 'corner 2' -e 'corner 3' \
  -e 'sweep ay 2 1 -0.5 model=linkage' -e 'corner 1.5 model=linkage'
out > $D/ay.jsonl
D=$D ks_lua <<'LUA' || fail "sweep ay rows differ from corner"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("D") .. "/ay.jsonl") do r[#r + 1] = json.decode(l) end
local function near(a, b, t, what) assert(type(a) == "number" and math.abs(a - b) <= t,
  string.format("%s = %s, want %.10g", what, tostring(a), b)) end
local sw = r[1]
assert(sw.sweep == "ay" and sw.model == "paper" and #sw.rows == 4, "sweep ay record")
for i, row in ipairs(sw.rows) do
  local c = r[1 + i]
  assert(row.ay == c.ay, "ay")
  near(row.roll_deg, c.roll_deg, 1e-12, "roll at AY " .. c.ay)
  near(row.pitch_deg, c.pitch_deg, 1e-12, "pitch at AY " .. c.ay)
  near(row.heave_mm, c.heave_mm, 1e-12, "heave at AY " .. c.ay)
  for _, k in ipairs({ "FL", "FR", "RL", "RR" }) do near(row["force_" .. k .. "_N"], c.springs[k].force_N, 1e-9, "force " .. k) end
end
near(sw.rows[4].roll_deg, 3.053, 0.001, "cornering table roll at AY 3")
local down = r[6]
assert(down.model == "linkage" and #down.rows == 3 and down.rows[2].ay == 1.5 and down.rows[3].ay == 1, "downward sweep")
near(down.rows[2].roll_deg, r[7].roll_deg, 1e-12, "linkage roll at 1.5")
LUA

# bad arguments name what is accepted; a failed sweep keeps the last one
expect_refused 'usage: sweep WORD \[ARGS\] STEP \[model=paper\|linkage\] \[threads=N\]$' -e 'sweep'
expect_refused 'usage: sweep ay AY0 AY1 STEP' -e 'sweep ay 0 1'
expect_refused 'sweep: STEP must not be zero' -e 'sweep ay 0 1 0'
expect_refused 'sweep: STEP -0.1 goes away from 0 to 1' -e 'sweep ay 0 1 -0.1'
expect_refused 'sweep: 100001 steps from 0 to 10 by 0.0001; at most 10001' -e 'sweep ay 0 10 0.0001'
expect_refused 'sweep ay: AY1 \(m/s\^2\) must be a finite number' -e 'sweep ay 0 x 1'
expect_refused "sweep: POINT must be AXLE_OR_CORNER.POINT \(e.g. front.N3\), not 'N3'" -e 'sweep N3 z 600 700 10'
expect_refused "sweep: unknown axle or corner 'middle' in 'middle.N3' \(accepted: front, rear, FL, FR, RL, RR\)" -e 'sweep middle.N3 z 600 700 10'
expect_refused "sweep front.N99: unknown hardpoint 'N99' \(a double wishbone has contact, N1, N3" -e 'sweep front.N99 z 600 700 10'
expect_refused "sweep: unknown axis 'w' \(accepted: x, y, z\)" -e 'sweep front.N3 w 600 700 10'
expect_refused 'usage: sweep POINT AXIS FROM TO STEP \[ay=AY\]' -e 'sweep front.N3 z 600 700'
expect_refused "sweep ay: unknown model 'adams'" -e 'sweep ay 0 1 0.5 model=adams'
# in line mode a failed sweep leaves the last sweep for plot sweep / export sweep
printf 'sweep ay 0 1 0.5\nsweep ay 0 1 0\nexport sweep %s/last.csv\n' "$D" | $KS --plain $V > $D/out 2> $D/err
grep -q 'sweep: STEP must not be zero' $D/err || fail "line mode: no message for the bad sweep"
[ "$(wc -l < $D/last.csv)" = 4 ] && [ "$(head -n 1 $D/last.csv)" = "ay,roll_deg,pitch_deg,heave_mm,force_FL_N,force_FR_N,force_RL_N,force_RR_N,load_FL_N,load_FR_N,load_RL_N,load_RR_N,lift_off" ] \
  || fail "export sweep after a failed sweep: $(cat $D/last.csv)"
rm -rf $D
finish
