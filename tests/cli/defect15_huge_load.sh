#!/bin/sh
# tests/cli/defect15_huge_load.sh - analyze 1e160 gave the roll axis
# direction (0, 0, 0) and analyze 1e200 a NaN point (w.w of the displacement
# overflowed), and the load check looked at D_r alone.  The linear step is
# linear in AY, so its roll axis is the same at any AY: at 1e160 and 1e200
# m/s^2 it is analyze 3's (direction (1, 0, 0), the point, the pitch 0); a
# load whose wrench overflows (1e305) is refused, never shown as NaN, also
# by corner.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect15
for ay in 3 1e160 1e200 1e300; do
  expect_exit 0 "$KS" -v "$V" --json -e "analyze $ay"
  out > "$T/$ay.json"
  expect_exit 0 "$KS" -v "$V" -e "analyze $ay"
  out | grep -Eiq 'nan|inf' && fail "analyze $ay shows $(out | grep -Ei 'nan|inf')"
  out | grep -A1 'S_r  roll axis' | grep -q 'direction  *1\.0000  *0\.0000  *0\.0000$' ||
    fail "analyze $ay: $(out | grep -A1 'S_r  roll axis' | tail -n 1)"
done
T=$T "$KS" -s /dev/stdin <<'LUA' || fail "the roll axis at a huge AY"
local json = dofile("tests/json.lua")
local function read(ay) return json.decode(assert(io.open(os.getenv("T") .. "/" .. ay .. ".json")):read("l")) end
local ref = read("3").roll_axis
assert(math.abs(ref.direction[1] - 1) < 1e-12, "analyze 3: direction " .. ref.direction[1])
for _, ay in ipairs({ "1e160", "1e200", "1e300" }) do
  local r = read(ay)
  local ax = r.roll_axis
  assert(ax.direction and ax.point and ax.pitch, ay .. ": the roll axis is null")
  for i = 1, 3 do
    assert(math.abs(ax.direction[i] - ref.direction[i]) <= 1e-12, string.format("%s: direction[%d] %.17g, want %.17g", ay, i, ax.direction[i], ref.direction[i]))
    assert(math.abs(ax.point[i] - ref.point[i]) <= 1e-9, string.format("%s: point[%d] %.17g mm, want %.17g", ay, i, ax.point[i], ref.point[i]))
  end
  assert(math.abs(ax.pitch) <= 1e-9, ay .. ": pitch " .. ax.pitch)
  -- the rest of the step scales with AY
  local s = tonumber(ay) / 3
  assert(math.abs(r.Dr[4] / s - read("3").Dr[4]) <= 1e-12 * math.abs(read("3").Dr[4]), ay .. ": roll " .. r.Dr[4])
end
LUA
for cmd in 'analyze 1e305' 'corner 1e308'; do
  expect_exit 1 "$KS" -v "$V" -e "$cmd" -e 'show vehicle'
  expect_err_match "^kinestat: (corner: )?at AY = 1e\+30[58] m/s\^2: (iteration 0: )?the load is too large to compute \(its wrench, forces or displacement overflow\)$"
  out | grep -Eiq 'nan' && fail "$cmd shows NaN"
done
finish
