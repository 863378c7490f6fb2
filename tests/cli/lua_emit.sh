#!/bin/sh
# tests/cli/lua_emit.sh - a study run with --json hands its result to a
# program as one JSON line, kinestat.emit(t), while its prints go to
# stderr: stdout holds the emitted lines alone, each read back by the
# tests' strict JSON parser (tests/json.lua) and its figures checked
# (Table 6: the roll at 3 m/s^2 is 3.0526 deg, and the study's own sum of
# the four wheel loads is the vehicle's weight).  From -s and from -e.
# kinestat.emit did not exist.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch lua_emit

cat > "$T/study.lua" <<'LUA'
local r = kinestat.corner(3)
print("solving the corner at 3 m/s^2:", r.converged)
local total = 0
for _, w in pairs(r.wheel_loads) do total = total + w end
print("done")
kinestat.emit({ ay = r.ay, roll_deg = r.roll_deg, total_N = total, loads = r.wheel_loads,
  name = kinestat.vehicle().name })
kinestat.emit(kinestat.show("corners").corners.FL)
LUA
expect_exit 0 "$KS" -v "$V" --json -s "$T/study.lua"
out > "$T/out"
err > "$T/err"
[ "$(wc -l < "$T/out")" = 2 ] || fail "two lines on stdout, got: $(head -c 400 "$T/out")"
printf 'solving the corner at 3 m/s^2:\ttrue\ndone\n' | cmp -s - "$T/err" || fail "the prints on stderr: $(cat "$T/err")"
T=$T "$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "the emitted lines"
local L = dofile("tests/rows.lua").lines(os.getenv("T") .. "/out")
local a = L[1]
assert(a.ay == 3, tostring(a.ay))
assert(string.format("%.4f", a.roll_deg) == "3.0526", tostring(a.roll_deg)) -- Table 6
-- the four wheel loads, summed here, carry the weight (the static loads' sum)
local sum = 0
for _, k in ipairs({ "FL", "FR", "RL", "RR" }) do sum = sum + a.loads[k] end
assert(math.abs(sum - a.total_N) < 1e-6, "the study's sum")
local veh = kinestat.show("vehicle")
local W = 0
for _, w in pairs(kinestat.corner(3).wheels) do W = W + w.static_N end
assert(math.abs(sum - W) < 1e-6 * W, "the loads at 3 m/s^2 carry the weight: " .. sum .. " vs " .. W)
assert(a.name == veh.name, a.name)
-- a record table emitted is the record's JSON: the wheel rate of Table 4
assert(string.format("%.3f", L[2].K) == "22.187", tostring(L[2].K))
LUA
# the emitted record is byte for byte the command's JSON
"$KS" -v "$V" --json -e 'show corners' > "$T/corners"
T=$T ks_lua <<'LUA' || fail "emit of a record table against show corners' JSON"
local rows = dofile("tests/rows.lua")
local fl = rows.lines(os.getenv("T") .. "/corners")[1].corners.FL
local e = rows.lines(os.getenv("T") .. "/out")[2]
local n = 0
for k, v in pairs(fl) do
  if type(v) == "number" then assert(v == e[k], k); n = n + 1 end
end
assert(n >= 3, "numbers compared: " .. n)
LUA

# from -e, and without --json (emit writes JSON; print its text to stdout)
expect_exit 0 "$KS" -v "$V" --json -e 'print("x")' -e 'kinestat.emit({ 1, 2, { a = true } })' -e 'corner 3'
[ "$(out | sed -n 1p)" = '[1,2,{"a":true}]' ] || fail "-e emit: $(out | head -c 300)"
[ "$(out | wc -l)" = 2 ] || fail "-e: two JSON lines, got $(out | head -c 300)"
[ "$(err)" = x ] || fail "-e print under --json: stderr $(err)"
expect_exit 0 "$KS" -v "$V" -e 'print("x")' -e 'kinestat.emit({ k = 0.5 })'
[ "$(out)" = "$(printf 'x\n{"k":0.5}')" ] || fail "without --json: $(out)"
# one value a call
expect_exit 1 "$KS" -v "$V" --json -e 'kinestat.emit(1, 2)'
expect_err_match 'usage: kinestat\.emit\(VALUE\)'
[ -s /tmp/ks_out.$$ ] && fail "a refused emit wrote: $(out)"
finish
