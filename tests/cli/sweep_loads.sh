# The four wheel loads of sweep ay and sweep ax (load_FL_N ..., static +
# change): each row's are the very loads of corner AY, brake DECEL or accel
# AX at its acceleration (their wheel_loads); they add up to the weight m g
# (1000 kg: 9806.65 N) at every row, to 0.2 mN (the equilibrium is iterated
# to a tolerance); the lateral load transfer balances the
# moment of m AY at the CG's height (900 mm over the contact points, track
# 1540 mm front, 1520 mm rear, the test's own lever rule for the static
# loads); a wheel whose load is <= 0 reads as lifting off (lift_off, the
# record's warning, the acceleration where it first does).  With a baseline
# pinned, baseline_load_FL_N ... are the baseline's own loads.  plot sweep
# loads draws them: its rows (--json and export sweep loads) are the
# abscissa and the loads alone, its script (a stand-in gnuplot keeps it)
# puts the four on one axis from 0, the lift-off marked, the baseline's
# dashed (sweep_loads_render.sh has a real gnuplot render it).
. tests/lib.sh
scratch sweep_loads
export KINESTAT_INIT=
expect_exit 0 $KS -v $V --json -e 'show vehicle' -e 'show hardpoints' -e 'sweep ay 0 10 2' -e "export sweep $T/ay.csv" \
  -e 'sweep ax -16 6 2' -e "export sweep $T/ax.csv" -e 'plot sweep loads to terminal' \
  -e "export sweep loads $T/axl.csv"
out > $T/sweep.jsonl
set -- -v $V --json
for ay in 0 2 4 6 8 10; do set -- "$@" -e "corner $ay"; done
for ax in 16 14 12 10 8 6 4 2; do set -- "$@" -e "brake $ax"; done
set -- "$@" -e 'corner 0 ax=0'
for ax in 2 4 6; do set -- "$@" -e "accel $ax"; done
expect_exit 0 $KS "$@"
out > $T/single.jsonl
T=$T ks_lua <<'LUA' || fail "the sweeps' wheel loads"
local t, T = dofile("tests/rows.lua"), os.getenv("T")
local r, s, near = t.lines(T .. "/sweep.jsonl"), t.lines(T .. "/single.jsonl"), t.near
assert(#r == 8 and #s == 18, "JSON lines: " .. #r .. " and " .. #s)
local veh, hp, ay, ax, plot = r[1], r[2].hardpoints, r[3], r[5], r[7]
local C = { "FL", "FR", "RL", "RR" }
local mg = veh.mass * 9.80665
assert(veh.mass == 1000 and veh.cg[3] == 900, "the paper's vehicle")
-- the static loads by the lever rule, from the contact points and the CG
local xf, xr = hp.FL.contact[1], hp.RL.contact[1]
local front = mg * (veh.cg[1] - xr) / (xf - xr)
local static = { FL = front / 2, FR = front / 2, RL = (mg - front) / 2, RR = (mg - front) / 2 }
-- each row: the single solve's loads, their sum the weight
local function same(row, one, what)
  assert(one.converged == true, what .. ": converged")
  local sum, lifted = 0, false
  for _, c in ipairs(C) do
    local k = "load_" .. c .. "_N"
    near(row[k], one.wheel_loads[c], 1e-9, what .. " " .. k)
    near(row[k], one.wheels[c].static_N + one.wheels[c].change_N, 1e-9, what .. " static + change " .. c)
    near(one.wheels[c].static_N, static[c], 1e-9, what .. " static " .. c)
    assert(one.wheels[c].lift_off == (row[k] <= 0), what .. " " .. c .. ": lift-off as corner says")
    lifted = lifted or row[k] <= 0
    sum = sum + row[k]
  end
  -- (to the iteration's convergence: the residual of its last step, < 0.05 mN here)
  near(sum, mg, 2e-4, what .. ": the four add up to m g")
  assert(row.lift_off == lifted, what .. ": lift_off " .. tostring(row.lift_off))
end
assert(#ay.rows == 6 and #ax.rows == 12, "rows: " .. #ay.rows .. " " .. #ax.rows)
for i, row in ipairs(ay.rows) do
  assert(row.ay == 2 * (i - 1) and s[i].ay == row.ay, "AY " .. row.ay)
  same(row, s[i], "AY " .. row.ay)
end
for i, row in ipairs(ax.rows) do
  local one = s[6 + i]
  assert(row.ax == 2 * i - 18 and one.ax == row.ax, "AX " .. row.ax .. ", single " .. tostring(one.ax))
  same(row, one, "AX " .. row.ax)
end
-- the lateral transfer balances the moment of m AY at the CG's height,
-- sum (load - static) y = -m AY h (y of the contact points, left > 0), to
-- the body's roll and heave (they move the CG and contact points a few mm)
local function moment(row, axis)
  local m = 0
  for _, c in ipairs(C) do m = m + (row["load_" .. c .. "_N"] - static[c]) * hp[c].contact[axis] * 1e-3 end
  return m
end
for _, i in ipairs({ 2, 3 }) do
  local row, want = ay.rows[i], -veh.mass * ay.rows[i].ay * veh.cg[3] * 1e-3
  near(moment(row, 2), want, 2e-3 * math.abs(want), "AY " .. row.ay .. ": roll moment of the transfer")
  -- the right wheels (the outer ones of AY > 0) gain what the left lose
  assert(row.load_FR_N > static.FR and row.load_FL_N < static.FL, "AY " .. row.ay .. ": towards the outer wheels")
end
for _, i in ipairs({ 7, 11 }) do -- AX -4 and 4: the same on both sides, front + when braking
  local row, want = ax.rows[i], -veh.mass * ax.rows[i].ax * veh.cg[3] * 1e-3
  near(row.load_FL_N, row.load_FR_N, 1e-9 * mg, "AX " .. row.ax .. ": left = right")
  near(moment(row, 1), want, 1.5e-2 * math.abs(want), "AX " .. row.ax .. ": pitch moment of the transfer")
  near(moment(row, 2), 0, 1e-6 * mg, "AX " .. row.ax .. ": no roll moment")
end
-- lift-off: FL and RL at AY 10 (not at 8), RL and RR braking at 16 m/s^2 (not at 14)
assert(ay.rows[6].lift_off and ay.rows[6].load_FL_N <= 0 and ay.rows[6].load_RL_N <= 0 and not ay.rows[5].lift_off, "AY lift-off")
assert(ay.lift_off_ay == 10 and ay.lift_off_ax == nil, "lift_off_ay " .. tostring(ay.lift_off_ay))
assert(ay.lift_off_warning == "wheels FL and RL lift off from AY = 10 m/s^2 (load <= 0): beyond it the result is not physical",
  ay.lift_off_warning)
assert(ax.rows[1].lift_off and ax.rows[1].load_RL_N <= 0 and not ax.rows[2].lift_off and ax.lift_off_ax == -16, "AX lift-off")
assert(ax.lift_off_warning:match("^wheels RL and RR lift off from AX = %-16 m/s%^2"), ax.lift_off_warning)
-- the CSVs: the record's rows, lift_off 1 or 0
for f, sw in pairs({ ay = ay, ax = ax }) do
  local rows, head = t.csv(T .. "/" .. f .. ".csv")
  assert(table.concat(head, ",") == f .. ",roll_deg,pitch_deg,heave_mm,force_FL_N,force_FR_N,force_RL_N,force_RR_N," ..
    "load_FL_N,load_FR_N,load_RL_N,load_RR_N,lift_off", f .. " CSV " .. table.concat(head, ","))
  for i, row in ipairs(rows) do
    for _, c in ipairs(C) do near(row["load_" .. c .. "_N"], sw.rows[i]["load_" .. c .. "_N"], 1e-6, f .. " CSV " .. c) end
    assert(row.lift_off == (sw.rows[i].lift_off and 1 or 0), f .. " CSV lift_off " .. i)
  end
end
-- plot sweep loads: the abscissa and the loads alone, the lift-off said
assert(plot.chart == "sweep" and plot.title:match("the four wheel loads %(static %+ change%) in the equilibrium against longitudinal"), plot.title)
assert(plot.lift_off_ax == -16 and #plot.rows == 12, "plot sweep loads")
for i, row in ipairs(plot.rows) do
  local n = 0
  for k in pairs(row) do n = n + 1 end
  assert(n == 6 and row.ax == ax.rows[i].ax and row.load_RR_N == ax.rows[i].load_RR_N and row.lift_off == ax.rows[i].lift_off,
    "plot row " .. i .. ": " .. n .. " members")
end
local rows, head = t.csv(T .. "/axl.csv")
assert(table.concat(head, ",") == "ax,load_FL_N,load_FR_N,load_RL_N,load_RR_N,lift_off", "export sweep loads " .. table.concat(head, ","))
assert(#rows == 12, "export sweep loads: 12 rows")
LUA

# the table: the loads beside the acceleration, yes where a wheel lifts off
expect_exit 0 $KS -v $V -e 'sweep ay 8 10 2'
expect_out_match '^ +ay +load_FL_N +load_FR_N +load_RL_N +load_RR_N +lift_off$'
expect_out_match '^ +8\.0000 +24\.2090 +4917\.0689 +150\.8991 +4714\.4730 +no$'
expect_out_match '^ +10\.0000 +-583\.0473 +5580\.5089 +-433\.1122 +5242\.3006 +yes$'
expect_err_match 'warning: wheels FL and RL lift off from AY = 10 m/s\^2'

# a baseline: baseline_load_FL_N ... are the file's own loads, the live ones the changed design's
expect_exit 0 $KS -v $V --json -e baseline -e 'set front.N3 dz=+28' -e 'sweep ay 0 6 2' -e 'plot sweep loads to terminal' \
  -e "export sweep loads $T/b.csv" -e 'corner 4' -e 'sweep ax -4 4 4' -e 'plot sweep loads to terminal' -e 'brake 4'
out > $T/base.jsonl
expect_exit 0 $KS -v $V --json -e 'corner 4' -e 'brake 4'
out > $T/file.jsonl
T=$T ks_lua <<'LUA' || fail "the baseline's wheel loads"
local t, T = dofile("tests/rows.lua"), os.getenv("T")
local b, f, near = t.lines(T .. "/base.jsonl"), t.lines(T .. "/file.jsonl"), t.near
local pay, live, pax, brake = b[4], b[6], b[8], b[9]
assert(pay.baseline and pay.baseline:match("as loaded from"), "the baseline said")
local row = pay.rows[3]
assert(row.ay == 4, "AY 4")
local moved = 0
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  near(row["baseline_load_" .. c .. "_N"], f[1].wheel_loads[c], 1e-9, "baseline load " .. c .. " at AY 4")
  near(row["load_" .. c .. "_N"], live.wheel_loads[c], 1e-9, "live load " .. c .. " at AY 4")
  near(pax.rows[1]["baseline_load_" .. c .. "_N"], f[2].wheel_loads[c], 1e-9, "baseline load " .. c .. " at AX -4")
  near(pax.rows[1]["load_" .. c .. "_N"], brake.wheel_loads[c], 1e-9, "live load " .. c .. " at AX -4")
  moved = moved + math.abs(row["load_" .. c .. "_N"] - row["baseline_load_" .. c .. "_N"])
end
assert(moved > 10, "the moved N3 changes the loads at AY 4: " .. moved)
for k in pairs(row) do
  assert(k == "ay" or k == "lift_off" or k:match("^load_%u%u_N$") or k:match("^baseline_load_%u%u_N$"), "plot sweep loads row: " .. k)
end
local rows, head = t.csv(T .. "/b.csv")
assert(table.concat(head, ",") == "ay,load_FL_N,load_FR_N,load_RL_N,load_RR_N,lift_off,baseline_load_FL_N,baseline_load_FR_N," ..
  "baseline_load_RL_N,baseline_load_RR_N", table.concat(head, ","))
near(rows[3].baseline_load_FL_N, f[1].wheel_loads.FL, 1e-6, "CSV baseline load FL")
LUA

# what plot sweep loads draws: the script of a stand-in gnuplot
. tests/charts_baseline_lib.sh
expect_exit 0 fake $KS -v $V -e 'sweep ay 0 10 2' -e 'plot sweep loads to terminal' -e 'plot sweep to terminal' \
  -e baseline -e 'set front.N3 dz=+28' -e 'sweep ax -6 6 2' -e 'plot sweep loads to terminal'
s0=$T/gp/script.0 s1=$T/gp/script.1 s2=$T/gp/script.2
for k in FL FR RL RR; do
  grep -q "wheel load $k" "$s0" || fail "plot sweep loads: no 'wheel load $k' in the key"
  grep -q "wheel load $k, baseline" "$s2" || fail "plot sweep loads with a baseline: no 'wheel load $k, baseline'"
  grep -q "wheel load $k" "$s1" && fail "plot sweep draws the wheel loads beside the forces"
done
grep -q 'set yrange \[0:\*\]' "$s0" || fail "plot sweep loads: its axis is not from 0"
grep -q 'x1y2' "$s0" && fail "plot sweep loads: a second axis"
grep -q 'wheel load, static + change (N)' "$s0" || fail "plot sweep loads: the axis' label"
grep -q 'lift-off between 8 and 10 m/s^2: not physical beyond' "$s0" || fail "plot sweep loads: the lift-off is not marked"
grep -q 'no wheel lifts off' "$s2" || fail "plot sweep loads -6 .. 6: the key does not say no wheel lifts off"
grep -q 'strut force FL' "$s1" || fail "plot sweep: the strut forces are gone"
[ "$(grep -c 'dt 2\|dashtype' "$s2")" -ge 4 ] || fail "plot sweep loads: the baseline's curves are not dashed: $(grep -c dashtype "$s2")"

# refused: a point sweep has no wheel loads; a word plot sweep does not know
expect_refused "plot sweep: the last sweep has no wheel loads \(run sweep ay AY0 AY1 STEP or sweep ax AX0 AX1 STEP first\)" \
  -e 'sweep front.N3 z 600 700 50' -e 'plot sweep loads'
expect_refused "plot sweep: unknown part 'lods'; did you mean 'loads'\? \(accepted: loads\)" -e 'sweep ay 0 2 1' -e 'plot sweep lods'

finish
