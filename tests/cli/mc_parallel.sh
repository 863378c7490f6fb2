# scripts/kinestat-parallel: GNU parallel runs the shards of an mc
# and of a doe; the merged rows are the whole run's byte for byte, and the
# statistics printed after an mc are mc summary's of the merged rows;
# --merge joins shards run elsewhere (a Slurm job array); bad calls are
# refused.
. tests/lib.sh
need parallel bash
scratch mc_parallel
D=$T
P=scripts/kinestat-parallel
# the script is POSIX sh: dash and bash (as `bash scripts/kinestat-parallel`) both read it
for s in sh bash; do $s -n $P 2> /tmp/ks_err.$$ || fail "$s -n $P: $(err)"; done
# the binary under test (the sanitizer pass has its own)
PK="sh $P --kinestat $KSABS"
MC='mc 90 seed=11 quantities=roll,K_RL'
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv" -e "mc summary $D/whole.csv"
out | sed -n '/^rows of/,$p' | tail -n +2 > $D/whole.stats
for n in 1 2 3; do
  expect_exit 0 timeout 120 $PK -n $n -j 2 -v $V -o $D/par$n.csv "$MC"
  cmp -s $D/par$n.csv $D/whole.csv || fail "$n shards under parallel differ from the whole run"
  out | sed -n '/^rows of/,$p' | tail -n +2 > $D/par$n.stats
  cmp -s $D/par$n.stats $D/whole.stats || fail "the statistics of $n merged shards differ: $(diff $D/par$n.stats $D/whole.stats | head -5)"
done
grep -Eq '^  mean +3\.05' $D/par3.stats || fail "no mean roll near 3.05 deg: $(head -5 $D/par3.stats)"
# -S N/: is this machine, N shards at once, run by the kinestat beside the
# script (not one on the PATH: no other machine is named)
expect_exit 0 timeout 120 sh $P -n 3 -S 2/: -v $V -o $D/here.csv "$MC"
cmp -s $D/here.csv $D/whole.csv || fail "3 shards under -S 2/: differ from the whole run: $(err | tail -3)"
# JSON lines, and a doe
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.jsonl"
expect_exit 0 timeout 120 $PK -n 3 -v $V -o $D/par.jsonl "$MC"
cmp -s $D/par.jsonl $D/whole.jsonl || fail "JSON lines of 3 shards under parallel differ"
W='doe front.N3.z 650 700 10 quantities=K_FL'
expect_exit 0 $KS -v $V -e "$W rows=$D/doe.csv"
expect_exit 0 timeout 120 $PK -n 4 -v $V -o $D/pdoe.csv "$W"
cmp -s $D/pdoe.csv $D/doe.csv || fail "4 shards of a doe under parallel differ"
# doe FILE.lua: the design file named relative to where the script is
# called, from another directory than the shards run in; each shard's
# threads= is the cores over the shards at once (-j), logged by a kinestat
# that records its words
mkdir -p $D/work
cat > $D/work/design.lua <<'LUA'
return {
  factors = { { "front.N3.z", 650, 700, 10 }, { "rear.N3.x", -1500, -1400, 50 } },
  quantities = { "roll", "K_FL" },
}
LUA
printf '#!/bin/sh\nprintf "%%s\\n" "$*" >> "%s/words"\nexec "%s" "$@"\n' "$D" "$KSABS" > $D/logks
chmod +x $D/logks
expect_exit 0 $KS -v $V -e "doe $D/work/design.lua rows=$D/design.csv"
[ "$(wc -l < $D/design.csv)" = 19 ] || fail "the design file's doe: $(wc -l < $D/design.csv) lines, want 18 variants and the header"
cores=$(parallel --will-cite --number-of-cores)
top=$(pwd)
for j in 1 2; do
  : > $D/words
  cd $D/work
  expect_exit 0 timeout 120 sh "$top/$P" --kinestat $D/logks -n 3 -j $j -v "$VABS" -o pdesign$j.csv 'doe design.lua'
  cd "$top"
  cmp -s $D/work/pdesign$j.csv $D/design.csv || fail "3 shards of doe design.lua (-j $j) differ from the whole run"
  per=$((cores / j)); [ $per -ge 1 ] || per=1
  [ "$(grep -c -- "--shard [123]/3 -e doe \"$D/work/design.lua\" threads=$per rows=shard\.[123]\.csv\$" $D/words)" = 3 ] ||
    fail "-j $j on $cores cores: the shards were not run with threads=$per and the design file's absolute path: $(cat $D/words)"
done
# a threads= given is kept
: > $D/words
expect_exit 0 timeout 120 sh $P --kinestat $D/logks -n 2 -v $V -o $D/t.csv "$MC threads=1"
[ "$(grep -c ' threads=1 rows=' $D/words)" = 2 ] && ! grep -q 'threads=.*threads=' $D/words || fail "threads= given: $(cat $D/words)"
expect_exit 1 $PK -n 2 -v $V -o $D/x.csv 'doe nowhere.lua'
expect_err_match "cannot read the design file 'nowhere.lua'"
# --merge: shards run by hand (as a job array would)
for k in 1 2; do expect_exit 0 $KS -v $V --shard $k/2 -e "$MC rows=$D/h$k.csv"; done
expect_exit 0 sh $P --merge $D/merged.csv $D/h1.csv $D/h2.csv
cmp -s $D/merged.csv $D/whole.csv || fail "--merge of 2 shards differs"
# refusals
expect_exit 1 $PK -n 2 -v $V -o $D/x.csv 'corner 3'
expect_err_match "only mc and doe run in shards"
expect_exit 1 $PK -n 0 -v $V -o $D/x.csv "$MC"
expect_err_match "the number of shards must be a whole number >= 1"
expect_exit 1 $PK -n 2 -v $V -o $D/x.csv "$MC rows=$D/y.csv"
expect_err_match "give the rows file with -o"
expect_exit 1 $PK -n 2 -v $V -o $D/x.csv 'mc 10 quantities=bogus'
expect_err_match "unknown quantity 'bogus'"
expect_exit 1 $PK -n 2 -v $D/none.lua -o $D/x.csv "$MC"
expect_err_match "cannot read the vehicle file"
finish
