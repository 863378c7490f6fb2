#!/bin/sh
# opt strut (paper eq. 36, Table 6; man/guide/optimisation.md), black-box: the JSON
# record, apply and undo, cornering with both optima, bad words.
. tests/lib.sh
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT

# the JSON of `opt strut front` has at least these keys (left side)
expect_exit 0 $KS --json -v $V -e 'opt strut front'
for k in axle K_before K_after gain_pct N1 N3 N1_before N3_before evaluations applied; do
  out | grep -q "\"$k\":" || fail "opt strut front: JSON key $k missing"
done
expect_out_match '^\{"axle":"front","K_before":22\.18[0-9]*,"K_after":29\.19[0-9]*,"gain_pct":31\.5[0-9]*,'
expect_out_match '"N1":\[1490,625\.3[0-9]*,205\],"N3":\[1509\.42[0-9]*,570,822\]'
expect_out_match '"applied":false'
expect_exit 0 $KS --json -v $V -e 'opt strut rear'
expect_out_match '"K_after":32\.86[0-9]*,"gain_pct":54\.9[0-9]*,'
expect_out_match '"N1":\[-1406\.2,678\.68[0-9]*,211\],"N3":\[-1605\.0[0-9]*,615,933\]'

# proposing leaves the model alone; apply writes it; undo restores it exactly
expect_exit 0 $KS --json -v $V -e 'show hardpoints'
out > "$T/orig"
expect_exit 0 $KS --json -v $V -e 'opt strut front' -e 'show hardpoints'
tail -n 1 /tmp/ks_out.$$ | cmp -s - "$T/orig" || fail "opt strut front (no apply) changed the model"
expect_exit 0 $KS --json -v $V -e 'opt strut both apply' -e 'show hardpoints' -e 'undo' -e 'show hardpoints'
sed -n 2p /tmp/ks_out.$$ | grep -q '"N1":\[1490,625\.3[0-9]*,205\]' || fail "apply: FL N1 is not the optimum"
sed -n 2p /tmp/ks_out.$$ | grep -q '"N1":\[1490,-625\.3[0-9]*,205\]' || fail "apply: FR N1 is not the mirrored optimum"
sed -n 4p /tmp/ks_out.$$ | cmp -s - "$T/orig" || fail "undo did not restore the original mounts exactly"

# optimisation table: both optima, corner 3.0: roll 2.133 deg; with RR off 4.363 deg, pitch -1.212 deg
expect_exit 0 $KS -v $V -e 'opt strut both apply' -e 'corner 3.0' -e 'spring RR off' -e 'corner 3.0'
out | grep -E '^roll ' | sed -n 1p | grep -q ' 2\.1328 ' || fail "roll with both optima: $(out | grep -E '^roll ' | head -1)"
out | grep -E '^roll ' | sed -n 2p | grep -q ' 4\.363[0-9] ' || fail "roll with both optima, RR off: $(out | grep -E '^roll ' | sed -n 2p)"
out | grep -E '^pitch ' | sed -n 2p | grep -q ' -1\.21[12][0-9] ' || fail "pitch with both optima, RR off: $(out | grep -E '^pitch ' | sed -n 2p)"

# objective=roll: the roll, pitch and K at the optimum beside the max-K optimum's
expect_exit 0 $KS --json -v $V -e 'opt strut both objective=roll 3'
expect_out_match '"objective":"roll","ay":3,"model":"paper","roll_deg":2\.13[0-9]*,"pitch_deg":-0\.0[0-9]*,'
expect_out_match '"max_K":\{"roll_deg":2\.1328[0-9]*,"pitch_deg":-0\.017[0-9]*,'
expect_out_match '"K_front":29\.19[0-9]*,"K_rear":32\.86[0-9]*'

# bad words: a usage message naming what is accepted, exit 1
expect_exit 1 $KS -v $V -e 'opt strut middle'
expect_err_match "unknown axle 'middle' \(accepted: front, rear, both\)"
expect_exit 1 $KS -v $V -e 'opt strut both objective=comfort 3'
expect_err_match "unknown objective 'comfort' \(accepted: K, roll\)"
expect_exit 1 $KS -v $V -e 'opt'
expect_err_match 'usage: opt strut front\|rear\|both'
expect_exit 1 $KS -e 'opt strut front'
expect_err_match 'no vehicle loaded'

# ... and the model is unchanged after a refusal (through the Lua API)
cat > "$T/refuse.lua" <<'LUA'
local before = kinestat.show("hardpoints").hardpoints.FL.N1
for _, words in ipairs({ { "strut", "middle" }, { "strut", "front", "objective=comfort", "apply" },
                         { "strut", "front", "3", "apply" }, { "strut", "both", "objective=roll", "0", "apply" } }) do
  local ok, msg = pcall(kinestat.opt, table.unpack(words))
  assert(not ok and msg:find("opt"), "refused: " .. table.concat(words, " "))
end
local after = kinestat.show("hardpoints").hardpoints.FL.N1
for i = 1, 3 do assert(before[i] == after[i], "the model changed after a refusal") end
assert(not pcall(kinestat.undo), "a refusal left something to undo")
-- vehicle objects: v:opt(...) on a copy, the live model untouched
local v = kinestat.load("vehicles/zhou2020.lua")
local r = v:opt("strut", "rear", "apply")
assert(r.applied == true and math.abs(r.K_after - 32.87) < 0.01)
-- the rear optimum alone: the roll at 3 m/s^2 drops from 3.053 to 2.409 deg
local c = v:corner(3)
assert(math.abs(c.roll_deg - 2.4085) < 0.0005 and math.abs(c.pitch_deg + 0.0450) < 0.0005, c.roll_deg)
assert(kinestat.show("hardpoints").hardpoints.RL.N1[1] == -1256.2, "the live model moved")
assert(math.abs(kinestat.corner(3.0).roll_deg - 3.0526) < 0.0005)
v:undo()
assert(math.abs(v:corner(3).roll_deg - 3.0526) < 0.0005, "undo on the vehicle object")
print("ok")
LUA
expect_exit 0 $KS -v $V -s "$T/refuse.lua"
expect_out_match '^ok$'
# a proposal says how to apply it; an applied optimum does not
expect_exit 0 $KS -v $V --json -e 'opt strut rear' -e 'opt strut rear apply'
out | sed -n 1p | grep -q '"applied":false,"apply_with":"opt strut rear apply"' || fail "no apply_with in the proposal"
out | sed -n 2p | grep -q '"apply_with"' && fail "apply_with after apply"
finish
