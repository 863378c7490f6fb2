# doe: a full factorial's rows are set + analyze at each variant
# (K 21.717 / 22.248 / 22.721 N/mm at front N3 z 650 / 675 / 700, as sweep
# gives them); a Latin hypercube puts one value in each of its N strata per
# factor; a design file gives the rows of the words; shards merge to the
# whole run's rows; bad designs are refused naming the word or the file.
. tests/lib.sh
scratch doe
D=$T
cat > $D/design.lua <<'LUA'
-- both front top mounts, and the rear one
return {
  factors = {
    { "front.N3.z", 650, 700, 25 },
    { "rear.N3.x", -1500, -1400, 100 },
  },
  quantities = { "K_FL", "K_RL", "roll_linear" },
}
LUA
W='doe front.N3.z 650 700 25 rear.N3.x -1500 -1400 100 quantities=K_FL,K_RL,roll_linear'
expect_exit 0 $KS -v $V --json -e "$W" -e "doe $D/design.lua" -e 'doe FL.N51.y 400 440 20 lhs=8 seed=4 quantities=K_FL' \
  -e 'show hardpoints' -e 'doe front.N3.z 650 700 rear.N3.x -1500 -1400 lhs=50 quantities=K_FL'
out > $D/doe.jsonl
set -- -v $V --json
for z in 650 675 700; do for x in -1500 -1400; do
  set -- "$@" -e "set front.N3 1401.5 420 $z" -e "set rear.N3 $x 465 782.9" -e 'analyze 3'
done; done
expect_exit 0 $KS "$@"
out > $D/set.jsonl
D=$D ks_lua <<'LUA' || fail "doe rows"
local json = dofile("tests/json.lua")
local function lines(f) local r = {} for l in io.lines(os.getenv("D") .. "/" .. f) do r[#r + 1] = json.decode(l) end return r end
local r, set = lines("doe.jsonl"), lines("set.jsonl")
local words, file, lhs, hp, big = table.unpack(r)
assert(words.design == "full factorial" and words.variants == 6 and #words.rows == 6 and words.failed == 0, "6 variants")
for i, row in ipairs(words.rows) do
  local a = set[3 * i]
  assert(row.variant == i, "variants in order")
  assert(row.front_N3_z_mm == 650 + 25 * ((i - 1) // 2) and row.rear_N3_x_mm == (i % 2 == 1 and -1500 or -1400),
    "the last factor fastest")
  assert(math.abs(row.K_FL_N_per_mm - a.corners.FL.K) < 1e-9, "K FL = set + analyze at variant " .. i)
  assert(math.abs(row.K_RL_N_per_mm - a.corners.RL.K) < 1e-9, "K RL = set + analyze at variant " .. i)
  assert(math.abs(row.roll_linear_deg - a.roll_deg) < 1e-9, "linear roll = set + analyze at variant " .. i)
end
assert(math.abs(words.rows[1].K_FL_N_per_mm - 21.7169) < 1e-4 and math.abs(words.rows[5].K_FL_N_per_mm - 22.7209) < 1e-4,
  "K FL 21.717 at z 650, 22.721 at z 700")
-- the design file gives the same rows
assert(file.file and #file.rows == 6, "the file's design")
for i, row in ipairs(file.rows) do
  for k, v in pairs(row) do assert(words.rows[i][k] == v, "file and words differ at " .. k) end
end
-- Latin hypercube: N values, one in each N-th of the range
assert(lhs.design == "latin hypercube" and #lhs.rows == 8, "8 variants")
local seen = {}
for _, row in ipairs(lhs.rows) do
  local y = row.FL_N51_y_mm
  assert(y > 400 and y < 440, "in the range")
  local s = math.floor((y - 400) / 5)
  assert(not seen[s], "two values in stratum " .. s)
  seen[s] = true
end
-- a corner factor moves that corner only, and the model is left alone
assert(hp.hardpoints.FL.N51[2] == 420, "the live model is unchanged")
local strata = { {}, {} }
for _, row in ipairs(big.rows) do
  local a = math.floor((row.front_N3_z_mm - 650) / 1)
  local b = math.floor((row.rear_N3_x_mm + 1500) / 2)
  assert(not strata[1][a] and not strata[2][b], "one value per stratum and factor")
  strata[1][a], strata[2][b] = true, true
end
LUA
# shards merge to the whole run's rows (Latin hypercube and full factorial)
for w in "$W" 'doe front.N3.z 650 700 rear.N3.x -1500 -1400 lhs=7 seed=9 quantities=K_FL'; do
  expect_exit 0 $KS -v $V -e "$w rows=$D/all.csv"
  : > $D/m.csv
  for k in 1 2 3; do
    expect_exit 0 $KS -v $V --shard $k/3 -e "$w rows=$D/s$k.csv"
    if [ $k = 1 ]; then cat $D/s1.csv >> $D/m.csv; else tail -n +2 $D/s$k.csv >> $D/m.csv; fi
  done
  cmp -s $D/m.csv $D/all.csv || fail "3 shards of '$w' differ from the whole"
done
head -n 1 $D/all.csv | grep -qx 'variant,K_FL_N_per_mm,front_N3_z_mm,rear_N3_x_mm' || fail "doe's header: $(head -n 1 $D/all.csv)"
# bad designs
expect_refused 'doe: the design is missing; usage: doe ' -e 'doe'
expect_refused "doe: front.N3.z: TO \(mm\) must be a finite number, not 'x'" -e 'doe front.N3.z 650 x 10'
expect_refused "doe: front.N3.z: STEP is missing" -e 'doe front.N3.z 650 700'
expect_refused "doe: POINT.AXIS must be AXLE_OR_CORNER.POINT.AXIS \(e.g. front.N3.z\), not 'front.N3.w'" -e 'doe front.N3.w 1 2 1'
expect_refused "doe front.N39: unknown hardpoint 'N39'" -e 'doe front.N39.z 650 700 10'
expect_refused "doe: front.N3.z: STEP must not be zero" -e 'doe front.N3.z 650 700 0'
expect_refused "doe: unknown option 'lhss=3'" -e 'doe front.N3.z 650 700 10 lhss=3'
printf 'os.execute("touch %s/pwned")\n' "$D" > $D/evil.lua
expect_refused "doe: $D/evil.lua:1: 'os' is not available" -e "doe $D/evil.lua"
[ ! -e $D/pwned ] || fail "a design file ran os.execute"
printf 'return { factors = { {"front.N3.z", 650} } }\n' > $D/short.lua
expect_refused "doe: $D/short.lua: factors\[1\]\[3\] \(TO\) must be a number" -e "doe $D/short.lua"
printf 'return 3\n' > $D/three.lua
expect_refused "doe: $D/three.lua: a design file returns a table" -e "doe $D/three.lua"
expect_refused "doe: $D/none.lua: cannot open the design file" -e "doe $D/none.lua"
finish
