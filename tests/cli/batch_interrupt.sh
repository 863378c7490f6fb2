# Ctrl-C in batch (-e): mc, doe and sweep stop, keep the rows they finished
# in order (mc and doe in their rows= file, with the statistics of what was
# finished; sweep in its record, saying where it stopped), the -e lines after
# them do not run, and the exit status is 130.  The progress shows on stderr
# when stderr is a terminal (script(1)'s pseudo-terminal here, all written
# to it kept in a file), never when it is a file.  Nothing depends on the
# machine's speed: the tests' hooks (man/guide/contributing.md: the tests' hooks) show the
# progress at every step (KINESTAT_TEST_PROGRESS_MS=0) and raise SIGINT at
# the 4th (KINESTAT_TEST_INTERRUPT_AT=4), so each run shows exactly three
# frames and stops after exactly its 4th chunk of 256 items (one thread:
# parallel.c's chunks of n / 64, at most 256).
. tests/lib.sh
need script
scratch batch_interrupt
hooks="KINESTAT_TEST_PROGRESS_MS=0 KINESTAT_TEST_INTERRUPT_AT=4"
# batch NAME LINE FRAME...: kinestat -v V -e LINE -e 'show vehicle', stdout
# to $T/NAME.out, stderr on the terminal ($T/NAME.tty); exit status 130,
# the lines after LINE not run, and the terminal shows each progress FRAME
# (a regular expression) and no other
batch() {
  name=$1 line=$2; shift 2
  printf 'exec env %s "%s" -v "%s" -e "%s" -e "show vehicle" > "%s"\n' "$hooks" "$KSABS" "$VABS" "$line" \
    "$T/$name.out" > "$T/$name.sh"
  script -qec "sh $T/$name.sh" "$T/$name.tty" > /dev/null < /dev/null
  rc=$?
  unwrap "$T/$name.out" > "$T/$name.u" && mv "$T/$name.u" "$T/$name.out" # (the record's texts on one line)
  [ "$rc" = 130 ] || fail "$name: exit status $rc, want 130"
  grep -q '^mass' "$T/$name.out" && fail "$name: the -e line after the interrupted one ran"
  grep -Faq "kinestat: interrupted (Ctrl-C) in -e '$line'; the lines after it were not run" "$T/$name.tty" ||
    fail "$name: no interruption message on stderr: $(cat -v "$T/$name.tty")"
  # the frames, each redrawn in place ("\r... NN%\033[K"), and "done" cleared at the end
  tr '\r' '\n' < "$T/$name.tty" | sed -n 's/\x1b\[K$//p' | grep -a '%$' > "$T/$name.frames"
  printf '%s\n' "$@" "done 100%" > "$T/$name.want"
  paste -d '\t' "$T/$name.want" "$T/$name.frames" | awk -F '\t' '$2 !~ "^" $1 "$" { bad = 1 } END { exit bad }' &&
    [ "$(wc -l < "$T/$name.frames")" = $(($# + 1)) ] ||
    fail "$name: the progress frames are not the first three steps' and done: $(tr '\n' '|' < "$T/$name.frames")"
}

# mc: the statistics of the 1024 finished samples, and exactly the first 1024 rows
batch mc "mc 100000 threads=1 seed=3 quantities=roll rows=$T/mc.csv" \
  '256 of 100000 samples +0%' '512 of 100000 samples +1%' '768 of 100000 samples +1%'
grep -Eq '^interrupted +after 1024 of 100000 samples \(Ctrl-C\): the statistics are of the finished ones$' \
  "$T/mc.out" || fail "mc: not interrupted after 1024 samples: $(head -c 400 "$T/mc.out")"
grep -Eq '^solved +1024$' "$T/mc.out" || fail "mc: solved is not the 1024 finished samples"
grep -Eq '^    mean +3\.05[0-9]+$' "$T/mc.out" || fail "mc: the mean roll of the finished samples is not about 3.05 deg"
[ "$(wc -l < "$T/mc.csv")" = 1025 ] || fail "mc: rows file: $(wc -l < "$T/mc.csv") lines for 1024 samples"
expect_exit 0 "$KS" -v "$V" -e "mc 1024 threads=2 seed=3 quantities=roll rows=$T/mc_k.csv"
cmp -s "$T/mc.csv" "$T/mc_k.csv" || fail "mc: the kept rows are not the first 1024 samples"

# doe: the first 1024 variants of the full factorial (10001 x 10, the last
# factor fastest): the last row is z 600 + 0.01 * 102, x -1500 + 3
batch doe "doe front.N3.z 600 700 0.01 rear.N3.x -1500 -1491 1 quantities=roll threads=1 rows=$T/doe.csv" \
  '256 of 100010 variants +0%' '512 of 100010 variants +1%' '768 of 100010 variants +1%'
grep -Eq '^interrupted +after 1024 of 100010 variants \(Ctrl-C\): the rows are the finished ones$' "$T/doe.out" ||
  fail "doe: not interrupted after 1024 variants: $(head -c 400 "$T/doe.out")"
[ "$(wc -l < "$T/doe.csv")" = 1025 ] || fail "doe: rows file: $(wc -l < "$T/doe.csv") lines for 1024 variants"
tail -n 1 "$T/doe.csv" | awk -F, '{ exit !($1 == 1024 && $3 > 601.0199 && $3 < 601.0201 && $4 == -1497) }' ||
  fail "doe: the last row is not variant 1024 at z 601.02, x -1497: $(tail -n 1 "$T/doe.csv")"
expect_exit 0 "$KS" -v "$V" -e "doe front.N3.z 600 601.02 0.01 rear.N3.x -1500 -1491 1 quantities=roll rows=$T/doe_k.csv"
head -n 1025 "$T/doe_k.csv" | cmp -s "$T/doe.csv" - || fail "doe: the kept rows are not the first 1024 variants"

# sweep: the record keeps the 624 steps finished (z 600 ... 609.345) and
# says it stopped at the next, z = 609.36
batch sweep "sweep front.N3 z 600 750 0.015 corner threads=1" \
  'what-if at 602\.34 mm +2%' 'what-if at 604\.68 mm +3%' 'what-if at 607\.02 mm +5%'
grep -Eq '^interrupted +at front\.N3 z = 609\.36 mm, after 624 of 10001 steps \(Ctrl-C\): the rows are the finished ones$' \
  "$T/sweep.out" || fail "sweep: not interrupted at 609.36 mm after 624 steps: $(tail -c 400 "$T/sweep.out")"
awk 'NF == 7 && $1 ~ /^6[0-9][0-9]\.[0-9]+$/' "$T/sweep.out" > "$T/sweep.rows"
[ "$(wc -l < "$T/sweep.rows")" = 624 ] || fail "sweep: the record holds $(wc -l < "$T/sweep.rows") rows, want 624"
[ "$(tail -n 1 "$T/sweep.rows" | awk '{ print $1 }')" = 609.3450 ] ||
  fail "sweep: the last row is not z = 609.345: $(tail -n 1 "$T/sweep.rows")"
expect_exit 0 "$KS" -v "$V" -e "sweep front.N3 z 600 609.345 0.015 corner threads=2"
out | awk 'NF == 7 && $1 ~ /^6[0-9][0-9]\.[0-9]+$/' | cmp -s "$T/sweep.rows" - ||
  fail "sweep: the kept rows are not the first 624 steps"

# stderr not a terminal: no progress written, though the hook would show
# every step's on a terminal, and the run interrupted all the same
expect_exit 130 env $hooks "$KS" -v "$V" -e 'mc 100000 threads=1 seed=3 quantities=roll'
expect_err_match "interrupted \(Ctrl-C\) in -e 'mc 100000 threads=1 seed=3 quantities=roll'"
grep -q "%" /tmp/ks_err.$$ && fail "progress on a stderr that is no terminal: $(head -c 200 /tmp/ks_err.$$)"
finish
