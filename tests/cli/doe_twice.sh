#!/bin/sh
# tests/cli/doe_twice.sh - a doe factor given twice moved its coordinate by
# both offsets under two labels (doe FL.N3.z 650 700 25 FL.N3.z 650 700 25:
# the row labelled 650/650 was K at z = 628, exit 0); so did an axle's factor
# and one of its corners on the same coordinate, and a design file listing a
# factor twice.  Each is refused as mc's points= refuses a point given
# twice, by the same check; factors on other axes, points or axles still
# run, each row the model with its coordinates set (set, then K).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch doe_twice

for d in 'FL.N3.z 650 700 25 FL.N3.z 650 700 25' 'front.N3.z 650 700 25 FL.N3.z 650 700 25' \
         'FL.strut_upper.z 650 700 25 front.N3.z 650 700 25' 'FL.N3.z 650 700 FL.N3.z 650 700 lhs=4'; do
  expect_exit 1 "$KS" -v "$V" -e "doe $d quantities=K_FL"
  expect_err_match '^kinestat: doe: FL\.N3\.z is given twice$'
  [ -s /tmp/ks_out.$$ ] && fail "doe $d printed a record: $(out | head -c 200)"
done
expect_exit 1 "$KS" -v "$V" -e 'doe FR.N3.z 650 700 25 front.N3.z 650 700 25'
expect_err_match '^kinestat: doe: FR\.N3\.z is given twice$'
# a design file: the message names the file and the factor
cat > "$T/twice.lua" <<'EOF'
return { factors = { { "rear.N3.x", -1500, -1400, 100 }, { "FL.N3.z", 650, 700, 25 }, { "front.N3.z", 650, 700, 25 } } }
EOF
expect_exit 1 "$KS" -v "$V" -e "doe $T/twice.lua"
expect_err_match "^kinestat: doe: $T/twice\.lua: factors\[3\]: FL\.N3\.z is given twice$"
# mc says it the same way (the shared check)
expect_exit 1 "$KS" -v "$V" -e 'mc 10 points=front.N3,FL.N3'
expect_err_match '^kinestat: mc: points: FL\.N3 is given twice$'
expect_exit 1 "$KS" -v "$V" -e 'mc 10 points=FR.N3:0.2,front.N3'
expect_err_match '^kinestat: mc: points: FR\.N3 is given twice$'

# other axes of one point, and the same point on two axles, are factors of their own
"$KS" -v "$V" -s /dev/stdin <<'LUA' || fail "doe of distinct factors"
local r = kinestat.doe("FL.N3.z", 650, 700, 25, "FL.N3.x", 1391.5, 1401.5, 10, "rear.N3.z", 650, 700, 50,
  { quantities = "K_FL,K_RL" })
assert(r.variants == 12 and r.solved == 12 and #r.rows == 12, "variants " .. r.variants)
local rl = kinestat.show("hardpoints").hardpoints.RL.N3
for i, row in ipairs(r.rows) do
  local v = kinestat.vehicle():copy()
  v:set("FL.N3", row.FL_N3_x_mm, 420, row.FL_N3_z_mm)
  v:set("rear.N3", rl[1], rl[2], row.rear_N3_z_mm)
  local c = v:show("corners").corners
  assert(math.abs(row.K_FL_N_per_mm - c.FL.K) < 1e-9 and math.abs(row.K_RL_N_per_mm - c.RL.K) < 1e-9,
    string.format("row %d (x %g z %g, rear z %g): K_FL %.10g K_RL %.10g, set gives %.10g %.10g", i, row.FL_N3_x_mm,
      row.FL_N3_z_mm, row.rear_N3_z_mm, row.K_FL_N_per_mm, row.K_RL_N_per_mm, c.FL.K, c.RL.K))
end
-- the z = 650 row is not the design's K (it moved)
assert(math.abs(r.rows[1].K_FL_N_per_mm - kinestat.show("corners").corners.FL.K) > 0.1, "row 1 is the design's K")
LUA
finish
