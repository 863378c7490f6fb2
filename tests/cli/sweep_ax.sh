# sweep ax AX0 AX1 STEP: the equilibrium of the load case at each AX, each
# row the very figures of the single solve (brake DECEL, accel AX, corner AY
# ax=AX with the same options); the paper's vehicle, lateral forces through
# the links, bias 0.6: brake 5 pitch 1.0730 deg, heave -6.471 mm, FL spring
# +831.53 N, RL -464.78 N; accel 3 (rear drive) -0.6681 deg, +7.202 mm,
# FL -591.64 N, RL +213.73 N; corner 3 ax=-4 roll 2.6395 deg, pitch 0.8839
# deg.  The options of brake and accel and a constant ay= go through, on
# any number of threads; the record, the table and the CSV; bad input.
. tests/lib.sh
scratch sweep_ax
expect_exit 0 $KS -v $V --json -e 'sweep ax -5 3 1 model=linkage' -e "export sweep $T/ax.csv" \
  -e 'sweep ax -5 3 1 model=linkage threads=1' -e 'sweep ax -4 0 2 ay=3 model=linkage' \
  -e 'sweep ax -5 -3 1 model=linkage brakes=inboard bias=0.7' -e 'sweep ax 1 3 2 model=linkage drive=all' \
  -e 'sweep ax -5 -5 1 gravity=on model=linkage' -e 'sweep ax 3 -5 -4'
out > $T/sweep.jsonl
# the single solves: every AX of the sweep, and those of the other sweeps
set -- -v $V --json
for ax in -5 -4 -3 -2 -1 0 1 2 3; do set -- "$@" -e "corner 0 ax=$ax model=linkage"; done
set -- "$@" -e 'brake 5 model=linkage' -e 'accel 3 model=linkage' -e 'corner 3 ax=-4 model=linkage' \
  -e 'corner 3 model=linkage' -e 'corner 3 ax=-2 model=linkage' -e 'corner 3 ax=0 model=linkage' \
  -e 'brake 5 model=linkage brakes=inboard bias=0.7' -e 'brake 4 model=linkage brakes=inboard bias=0.7' \
  -e 'brake 3 model=linkage brakes=inboard bias=0.7' -e 'accel 1 model=linkage drive=all' \
  -e 'accel 3 model=linkage drive=all' -e 'brake 5 gravity=on model=linkage' -e 'accel 3' -e 'brake 1' -e 'brake 5'
expect_exit 0 $KS "$@"
out > $T/single.jsonl
T=$T ks_lua <<'LUA' || fail "sweep ax's rows differ from the single solves"
local t, T = dofile("tests/rows.lua"), os.getenv("T")
local r, s, near = t.lines(T .. "/sweep.jsonl"), t.lines(T .. "/single.jsonl"), t.near
assert(#r == 8 and #s == 24, "JSON lines: " .. #r .. " and " .. #s)
local corners = { "FL", "FR", "RL", "RR" }
-- a row holds its single solve's roll, pitch, heave and strut forces
local function same(row, one, what)
  assert(one.converged == true, what .. ": the single solve converged")
  near(row.roll_deg, one.roll_deg, 1e-9, what .. " roll")
  near(row.pitch_deg, one.pitch_deg, 1e-9, what .. " pitch")
  near(row.heave_mm, one.heave_mm, 1e-9, what .. " heave")
  for _, c in ipairs(corners) do near(row["force_" .. c .. "_N"], one.springs[c].force_N, 1e-7, what .. " force " .. c) end
end
local sw = r[1]
assert(sw.chart == "sweep" and sw.sweep == "ax" and sw.x == "ax" and sw.model == "linkage" and sw.ay == 0,
  "the record's head")
assert(sw.load.brake_bias == 0.6 and sw.load.drive_front == 0 and sw.load.brakes.front == "outboard" and
  sw.load.gravity == false, "the load case's assumptions")
assert(#sw.rows == 9, "nine rows, got " .. #sw.rows)
for i, row in ipairs(sw.rows) do
  assert(row.ax == i - 6, "row " .. i .. " at AX " .. tostring(row.ax))
  same(row, s[i], "AX " .. row.ax)
end
-- the figures: brake 5 and accel 3
local b, a = sw.rows[1], sw.rows[9]
near(b.pitch_deg, 1.0730, 6e-5, "brake 5 pitch"); near(b.heave_mm, -6.471, 6e-4, "brake 5 heave")
near(b.force_FL_N, 831.53, 6e-3, "brake 5 FL"); near(b.force_RL_N, -464.78, 6e-3, "brake 5 RL")
near(a.pitch_deg, -0.6681, 6e-5, "accel 3 pitch"); near(a.heave_mm, 7.202, 6e-4, "accel 3 heave")
near(a.force_FL_N, -591.64, 6e-3, "accel 3 FL"); near(a.force_RL_N, 213.73, 6e-3, "accel 3 RL")
same(b, s[10], "brake 5"); same(a, s[11], "accel 3")
near(b.roll_deg, 0, 1e-12, "no roll in a straight line")
near(sw.rows[6].pitch_deg, 0, 1e-12, "AX 0: pitch"); near(sw.rows[6].heave_mm, 0, 1e-12, "AX 0: heave")
-- on one thread the same rows, in the same order
assert(r[2].exported == "sweep" and r[2].rows == 9, "export sweep")
for i, row in ipairs(r[3].rows) do
  for k, v in pairs(row) do assert(sw.rows[i][k] == v, "threads=1: row " .. i .. " " .. k) end
end
-- a constant AY beside AX: corner 3 ax=-4 (roll 2.6395, pitch 0.8839), ax=-2, ax=0
local c = r[4]
assert(c.ay == 3 and #c.rows == 3, "ay=3: three rows")
near(c.rows[1].roll_deg, 2.6395, 6e-5, "corner 3 ax=-4 roll"); near(c.rows[1].pitch_deg, 0.8839, 6e-5, "corner 3 ax=-4 pitch")
near(c.rows[1].heave_mm, -4.803, 6e-4, "corner 3 ax=-4 heave")
for k, f in ipairs({ -248.65, 1608.89, -1256.71, 484.19 }) do near(c.rows[1]["force_" .. corners[k] .. "_N"], f, 6e-3, "corner 3 ax=-4 " .. corners[k]) end
same(c.rows[1], s[12], "corner 3 ax=-4"); same(c.rows[2], s[14], "corner 3 ax=-2"); same(c.rows[3], s[15], "corner 3 ax=0")
same(c.rows[3], s[13], "corner 3 (ax=0 is the cornering)")
-- the options go through: inboard brakes with bias 0.7, all-wheel drive, gravity
local ib = r[5]
assert(ib.load.brakes.front == "inboard" and ib.load.brakes.rear == "inboard" and ib.load.brake_bias == 0.7, "brakes=inboard bias=0.7 said")
for i = 1, 3 do same(ib.rows[i], s[15 + i], "inboard, bias 0.7, AX " .. ib.rows[i].ax) end
local aw = r[6]
assert(aw.load.drive_front == 0.5, "drive=all said")
same(aw.rows[1], s[19], "all-wheel drive, AX 1"); same(aw.rows[2], s[20], "all-wheel drive, AX 3")
local g = r[7]
assert(g.load.gravity == true and #g.rows == 1, "gravity=on said")
same(g.rows[1], s[21], "gravity, AX -5")
near(g.rows[1].pitch_deg, 1.0439, 6e-5, "brake 5 gravity=on pitch"); near(g.rows[1].heave_mm, -6.317, 6e-4, "brake 5 gravity=on heave")
-- downwards, the paper's model by default: AX 3, -1, -5
local d = r[8]
assert(d.model == "paper" and #d.rows == 3 and d.rows[1].ax == 3 and d.rows[3].ax == -5, "a sweep downwards")
same(d.rows[1], s[22], "AX 3, model paper"); same(d.rows[2], s[23], "AX -1"); same(d.rows[3], s[24], "AX -5")
-- the CSV behind plot sweep: the rows, AX first
local csv, names = t.csv(T .. "/ax.csv")
local head = table.concat(names, ",")
assert(head == "ax,roll_deg,pitch_deg,heave_mm,force_FL_N,force_FR_N,force_RL_N,force_RR_N,load_FL_N,load_FR_N,load_RL_N,load_RR_N,lift_off", "CSV header " .. head)
assert(#csv == 9, "CSV: nine rows")
for i, row in ipairs(csv) do
  for k, v in pairs(row) do
    local want = sw.rows[i][k]
    if type(want) == "boolean" then assert(v == (want and 1 or 0), "CSV row " .. i .. " " .. k)
    else near(v, want, 1e-8 * math.max(1, math.abs(v)), "CSV row " .. i .. " " .. k) end
  end
end
LUA
# the table: a column of AX beside roll, pitch, heave and the forces
expect_exit 0 $KS -v $V -e 'sweep ax -5 3 4 model=linkage'
expect_out_match '^ +ax +roll_deg +pitch_deg +heave_mm +force_FL_N +force_FR_N +force_RL_N +force_RR_N$'
expect_out_match '^ +-5\.0000 +0\.0000 +1\.0730 +-6\.4713 +831\.5283 '
expect_out_match '^swept +ax$'
# an export kinestat wrote (AX its first column) is replaced; the vehicle file never
expect_exit 0 $KS -v $V -e 'sweep ax -1 1 1' -e "export sweep $T/ax.csv"
[ "$(wc -l < $T/ax.csv)" = 4 ] || fail "export sweep did not replace its own CSV: $(cat $T/ax.csv)"
# from Lua: the command is the API's function
$KS -v $V -s /dev/stdin <<'LUA' || fail "sweep ax from Lua"
local r = kinestat.sweep("ax", -5, -5, 1, { model = "linkage", ay = 3 })
assert(r.sweep == "ax" and r.ay == 3 and #r.rows == 1, "the record from Lua")
local c = kinestat.corner(3, { ax = -5, model = "linkage" })
assert(math.abs(r.rows[1].roll_deg - c.roll_deg) < 1e-9 and math.abs(r.rows[1].pitch_deg - c.pitch_deg) < 1e-9, "Lua: the row is corner 3 ax=-5")
LUA
# a step that fails keeps the rows before it, naming its AX; the first step failing is an error
expect_exit 0 $KS -v $V -e 'sweep ax 0 60 20' -e "export sweep $T/kept.csv"
expect_out_match '^stopped +at AX = 40 m/s\^2: iteration 1: front corner FL:'
[ "$(wc -l < $T/kept.csv)" = 3 ] || fail "export sweep: not the 2 rows kept: $(cat $T/kept.csv)"
expect_exit 1 $KS -v $V -e 'sweep ax 40 60 20'
expect_err_match '^kinestat: sweep: at AX = 40 m/s\^2: iteration 1: front corner FL: cannot close'
# Ctrl-C (the tests' hook: a SIGINT at the 3rd poll, after 3 chunks of 156 steps on one thread)
printf 'sweep ax -5 5 0.001 threads=1\nexport sweep %s/int.csv\n' "$T" > $T/in
expect_exit 0 env KINESTAT_TEST_INTERRUPT_AT=3 $KS --plain $V < $T/in
unwrap /tmp/ks_out.$$ | grep -Eq '^interrupted +at AX = -4\.532 m/s\^2, after 468 of 10001 steps \(Ctrl-C\): the rows are the finished ones$' ||
  fail "not interrupted at AX = -4.532 after 468 steps: $(grep -A1 interrupted /tmp/ks_out.$$) $(err)"
[ "$(wc -l < $T/int.csv)" = 469 ] || fail "export sweep: $(wc -l < $T/int.csv) lines for the 468 steps kept"
# bad input: said, exit 1
expect_refused '^kinestat: sweep ax: STEP \(m/s\^2\) is missing; usage: sweep ax AX0 AX1 STEP \[model=paper\|linkage\] \[bias=P\]' -e 'sweep ax -5 3'
expect_refused '^kinestat: sweep: STEP must not be zero' -e 'sweep ax -5 3 0'
expect_refused '^kinestat: sweep: STEP 1 goes away from 3 to -5' -e 'sweep ax 3 -5 1'
expect_refused "^kinestat: sweep ax: bias must be from 0 to 1, not '1\.5'" -e 'sweep ax -5 0 1 bias=1.5'
expect_refused "^kinestat: sweep ax: unknown brakes 'drum'" -e 'sweep ax -5 0 1 brakes=drum'
expect_refused '^kinestat: sweep: 80001 steps from -5 to 3 by 0\.0001; at most 10001' -e 'sweep ax -5 3 0.0001'
finish
