# threads= changes how fast, never what: doe's rows and sweep's
# records are byte for byte the same on 1, 2 and 3 threads (mc's are in
# mc.sh), and the default (the processors online) gives them too.
. tests/lib.sh
scratch threads_same
D=$T
DOE='doe front.N3.z 650 700 10 rear.N3.x -1500 -1400 50 quantities=roll,K_FL'
for t in 1 2 3; do
  expect_exit 0 $KS -v $V -e "$DOE threads=$t rows=$D/doe$t.csv"
  expect_exit 0 $KS -v $V --json -e "sweep ay 0 7 0.5 threads=$t"
  sed 's/"threads":[0-9]*,\{0,1\}//' /tmp/ks_out.$$ > "$D/ay$t.json"
  expect_exit 0 $KS -v $V --json -e "sweep front.N3 z 600 750 10 corner threads=$t"
  sed 's/"threads":[0-9]*,\{0,1\}//' /tmp/ks_out.$$ > "$D/pt$t.json"
done
expect_exit 0 $KS -v $V -e "$DOE rows=$D/doe0.csv"
[ "$(wc -l < "$D/doe1.csv")" = 19 ] || fail "doe: 18 variants and a header, not $(wc -l < "$D/doe1.csv") lines"
for t in 0 2 3; do
  cmp -s "$D/doe1.csv" "$D/doe$t.csv" || fail "doe: the rows on ${t:-the default} threads differ from one thread's"
done
for t in 2 3; do
  cmp -s "$D/ay1.json" "$D/ay$t.json" || fail "sweep ay: $t threads differ from one"
  cmp -s "$D/pt1.json" "$D/pt$t.json" || fail "sweep POINT: $t threads differ from one"
done
# and the figures are the paper's: roll 3.0526 deg at AY 3 (the sweep's 7th row)
grep -q '"ay":3,"roll_deg":3\.05257[0-9]' "$D/ay1.json" || fail "sweep ay: no roll 3.0526 at AY 3: $(head -c 300 "$D/ay1.json")"
finish
