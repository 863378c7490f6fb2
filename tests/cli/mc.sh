# mc: tol=0 gives no spread (every sample is the model: roll
# 3.0526 deg at AY 3, cornering table); a seed gives the same rows byte for byte
# whatever the threads (1, 2, 3) and however the samples are sharded (1, 2
# and 3 shards, merged); mc summary of the rows gives mc's statistics; the
# mean of a small tolerance approaches the model's value and the standard
# deviation doubles with tol; failed samples are counted, all failing is
# an error; kinestat.shard() shares as mc does; bad words are refused.
. tests/lib.sh
scratch mc
D=$T
MC='mc 60 seed=7 quantities=roll,K_FL,camber_gain_FL'
for t in 1 2 3; do
  expect_exit 0 $KS -v $V -e "$MC threads=$t rows=$D/t$t.csv"
done
cmp -s $D/t1.csv $D/t2.csv && cmp -s $D/t1.csv $D/t3.csv || fail "the rows differ between 1, 2 and 3 threads"
[ "$(wc -l < $D/t1.csv)" = 61 ] || fail "60 rows and a header: $(wc -l < $D/t1.csv)"
head -n 1 $D/t1.csv | grep -q '^sample,roll_deg,K_FL_N_per_mm,camber_gain_FL_deg_per_mm,d_FL_N1_x_mm,d_FL_N1_y_mm,' \
  || fail "the header: $(head -c 200 $D/t1.csv)"
for n in 1 2 3; do
  k=1; : > $D/merged$n.csv
  while [ $k -le $n ]; do
    expect_exit 0 $KS -v $V --shard $k/$n -e "$MC rows=$D/s$k.csv"
    if [ $k = 1 ]; then cat $D/s$k.csv >> $D/merged$n.csv; else tail -n +2 $D/s$k.csv >> $D/merged$n.csv; fi
    k=$((k + 1))
  done
  cmp -s $D/merged$n.csv $D/t1.csv || fail "$n shards merged differ from the whole run"
done
# a shard's record says which samples it solved
expect_exit 0 $KS -v $V --shard 2/3 -e "$MC"
expect_out_match '^shard +2/3$'
expect_out_match '^its samples +21\.\.40$'
# JSON lines too
expect_exit 0 $KS -v $V -e "$MC threads=1 rows=$D/a.jsonl"
expect_exit 0 $KS -v $V --shard 1/2 -e "$MC rows=$D/b1.jsonl"
expect_exit 0 $KS -v $V --shard 2/2 -e "$MC rows=$D/b2.jsonl"
cat $D/b1.jsonl $D/b2.jsonl | cmp -s - $D/a.jsonl || fail "JSON lines of 2 shards differ from the whole run"
# the statistics: mc, and mc summary of its rows (CSV and JSON lines)
expect_exit 0 $KS -v $V --json -e "$MC" -e "mc summary $D/t1.csv" -e "mc summary $D/a.jsonl" \
  -e 'mc 20 tol=0 quantities=roll,K_FL' -e 'corner 3' \
  -e 'mc 400 tol=0.01 seed=3 quantities=roll,K_FL' -e 'mc 400 tol=0.02 seed=3 quantities=roll,K_FL' \
  -e 'mc 4 tol=1000 dist=uniform seed=1 quantities=roll keep=points' -e 'analyze' \
  -e 'mc 300 tol=0.01 dist=uniform seed=3 quantities=roll,K_FL'
out > $D/stats.jsonl
D=$D ks_lua <<'LUA' || fail "mc statistics"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("D") .. "/stats.jsonl") do r[#r + 1] = json.decode(l) end
local mc, sumc, sumj, zero, corner, a, b, bad, an, uni = table.unpack(r)
local function same(x, y, what)
  for q, s in pairs(x.statistics) do
    for k, v in pairs(s) do
      assert(y.statistics[q][k] == v, string.format("%s: %s %s: %s vs %s", what, q, k, tostring(v), tostring(y.statistics[q][k])))
    end
  end
  for q, list in pairs(x.contributions) do
    for i, c in ipairs(list) do
      local d = y.contributions[q][i]
      assert(d.point == c.point and d.axis == c.axis and d.rank_corr == c.rank_corr, what .. ": contributions of " .. q)
    end
  end
end
assert(mc.samples == 60 and mc.solved == 60 and mc.failed == 0 and mc.coordinates == 176, "mc 60: 176 coordinates (every point but the contact point, and the 5 link dimensions, of each corner)")
same(mc, sumc, "mc summary of the CSV")
same(mc, sumj, "mc summary of the JSON lines")
assert(sumc.samples == 60, "mc summary counts the rows")
-- tol = 0: every sample is the model
local roll0 = corner.roll_deg
for _, q in ipairs({ "roll", "K_FL" }) do
  local s = zero.statistics[q]
  assert(s.sd == 0 and s.min == s.max and s.p1 == s.p99, "tol=0: no spread of " .. q)
end
assert(zero.statistics.roll.mean == roll0 and math.abs(roll0 - 3.0526) < 1e-4, "tol=0: the roll of corner 3 (cornering table)")
assert(math.abs(zero.statistics.K_FL.mean - 22.187) < 1e-3, "tol=0: K FL 22.187 N/mm (paper example)")
-- small tolerances: the mean near the model's value, the sd linear in tol
for _, q in ipairs({ "roll", "K_FL" }) do
  local sa, sb = a.statistics[q], b.statistics[q]
  local nominal = q == "roll" and roll0 or zero.statistics.K_FL.mean
  assert(sa.sd > 0, "a spread")
  assert(math.abs(sb.sd / sa.sd - 2) < 0.01, string.format("%s: sd %.6g at tol 0.02, %.6g at 0.01: not twice", q, sb.sd, sa.sd))
  assert(math.abs(sa.mean - nominal) < 4 * sa.sd / math.sqrt(400), q .. ": the mean is off the model's value")
  assert(math.abs(sb.mean - nominal) < 4 * sb.sd / math.sqrt(400), q .. ": the mean is off the model's value (tol 0.02)")
  assert(sa.p1 < sa.p5 and sa.p5 < sa.p50 and sa.p50 < sa.p95 and sa.p95 < sa.p99 and sa.min <= sa.p1 and sa.p99 <= sa.max,
    "percentiles in order")
  -- uniform on +-tol: sd of each deviation tol/sqrt(3), against tol/3 for normal
  local su = uni.statistics[q]
  assert(su.sd > sa.sd * 1.5 and su.sd < sa.sd * 2, string.format("%s: uniform sd %.4g against normal %.4g", q, su.sd, sa.sd))
end
assert(a.contributions.K_FL[1].point:match("^FL%."), "K FL moves with FL's points")
assert(math.abs(a.contributions.K_FL[1].rank_corr) > 0.3, "a clear first contributor of K FL")
-- a huge tolerance: samples fail, are counted and left out
assert(bad.samples == 4 and bad.failed == 3 and bad.solved == 1, "failed samples counted")
assert(bad.first_failure:match("^sample %d+: "), "the first failure names its sample")
LUA
# every sample failing is an error; so are bad words
expect_exit 1 $KS -v $V -e 'mc 4 tol=1000 dist=uniform seed=2 quantities=roll keep=points'
expect_err_match "mc: every one of the 4 samples failed \(the first: sample 1: front corner FR: N4: "
expect_refused "mc: N must be a whole number from 1 to 1e\+08, not '0'" -e 'mc 0'
expect_refused "mc: N must be a whole number from 1 to 1e\+08, not '-5'" -e 'mc -5'
expect_refused "mc: unknown quantity 'bogus' \(accepted: roll, pitch" -e 'mc 10 quantities=roll,bogus'
expect_refused "mc front.N99: unknown hardpoint 'N99' \(a double wishbone has contact, N1, N3" -e 'mc 10 points=front.N99'
expect_refused "mc: unknown axle or corner 'middle' in 'middle.N3'" -e 'mc 10 points=middle.N3'
expect_refused "mc: points: the tolerance after ':' in 'front.N3:x' must be a finite number >= 0" -e 'mc 10 points=front.N3:x'
expect_refused "mc: tol must be from 0 to 1000, not '-1'" -e 'mc 10 tol=-1'
expect_refused "mc: unknown dist 'gauss' \(accepted: normal, uniform\)" -e 'mc 10 dist=gauss'
expect_refused "kinestat: --shard 4/3: must be K/N with 1 <= K <= N" --shard 4/3 -e 'mc 10'
expect_refused "kinestat: --shard 0/3: must be K/N" --shard 0/3 -e 'mc 10'
expect_refused "kinestat: --shard 2: must be K/N" --shard 2 -e 'mc 10'
expect_refused "mc summary: $D/none.csv: cannot open" -e "mc summary $D/none.csv"
printf 'a,b\n1,2\n' > $D/other.csv
expect_refused "mc summary: $D/other.csv: not a rows file of mc" -e "mc summary $D/other.csv"
printf 'sample,roll_deg\n1,3.05\n2,x\n' > $D/broken.csv
expect_refused "mc summary: $D/broken.csv:3: not a row of mc's rows file" -e "mc summary $D/broken.csv"
# mc summary reads JSON lines as a JSON library does (json-c): the spaces of
# Python's json.dumps, keys in another order, a failed sample's null; the
# statistics are those of the rows as mc wrote them
sed -e 's/,"/, "/g' -e 's/":/": /g' $D/a.jsonl > $D/spaced.jsonl
sed -n 2p $D/spaced.jsonl | grep -q '^{"sample": 2, "roll_deg": ' || fail "the spaced JSON lines: $(sed -n 2p $D/spaced.jsonl | head -c 80)"
expect_exit 0 $KS -v $V -e "mc summary $D/a.jsonl"
out | tail -n +2 > $D/sum_plain
expect_exit 0 $KS -v $V -e "mc summary $D/spaced.jsonl"
out | tail -n +2 > $D/sum_spaced
cmp -s $D/sum_plain $D/sum_spaced || fail "mc summary of spaced JSON lines differs: $(diff $D/sum_plain $D/sum_spaced | head -5)"
grep -Eq '^samples +60$' $D/sum_spaced || fail "mc summary of spaced JSON lines: not 60 samples"
printf '{"sample": 1, "K_FL_N_per_mm": 22.0, "roll_deg": 3.0}\n{"roll_deg": null, "sample": 2, "K_FL_N_per_mm": null}\n{ "K_FL_N_per_mm" : 24.5 , "sample" : 3 , "roll_deg" : 3.5 }\n' > $D/order.jsonl
expect_exit 0 $KS -v $V -e "mc summary $D/order.jsonl"
expect_out_match '^failed \(left out\) +1$'
expect_out_match '^  mean +23\.2500 +3\.2500$'
printf '{"sample": 1, "roll_deg": 3.0}\n{"sample": 2, "roll_deg": "3.1"}\n' > $D/str.jsonl
expect_refused "mc summary: $D/str.jsonl:2: not a row of mc's rows file \(\"roll_deg\" is a string, not a number or null\)" -e "mc summary $D/str.jsonl"
printf '{"sample": 1, "roll_deg": 3.0}\n{"sample": 2}\n' > $D/miss.jsonl
expect_refused "mc summary: $D/miss.jsonl:2: .*no \"roll_deg\"" -e "mc summary $D/miss.jsonl"
printf '{"sample": 1, "roll_deg": 3.0}\n{"sample": 2, "roll_deg": 3.1, "pitch_deg": 0}\n' > $D/extra.jsonl
expect_refused "mc summary: $D/extra.jsonl:2: .*the key \"pitch_deg\" is not one of the first line's" -e "mc summary $D/extra.jsonl"
printf '{"sample": 1, "roll_deg": 3.0}\n{"sample": 2, "roll_deg": 3.1\n' > $D/cut.jsonl
expect_refused "mc summary: $D/cut.jsonl:2: not a row of mc's rows file \(not JSON at column" -e "mc summary $D/cut.jsonl"
# per-point tolerances: a point with tolerance 0 does not move
expect_exit 0 $KS -v $V -e "mc 20 points=FL.N3:0,FL.N4 tol=0.2 quantities=K_FL rows=$D/pp.csv"
awk -F, 'NR > 1 && ($3 != "0.000000" || $4 != "0.000000" || $5 != "0.000000" || $6 == "0.000000") { bad = 1 } END { exit bad }' $D/pp.csv \
  || fail "FL.N3:0 moved, or FL.N4 did not: $(sed -n 2p $D/pp.csv)"
# kinestat.shard(): K, N and the share of a count, as mc shares its samples
"$KS" --shard 2/3 -s /dev/stdin <<'LUA' || fail "kinestat.shard()"
local k, n = kinestat.shard()
assert(k == 2 and n == 3, "kinestat.shard() = 2, 3")
local first, last = kinestat.shard(60)
assert(first == 21 and last == 40, "shard 2 of 3 of 60: 21..40, got " .. first .. ".." .. last)
LUA
ks_lua <<'LUA' || fail "kinestat.shard() unsharded"
local k, n = kinestat.shard()
local first, last = kinestat.shard(10)
assert(k == 1 and n == 1 and first == 1 and last == 10, "one shard: all")
LUA
finish
