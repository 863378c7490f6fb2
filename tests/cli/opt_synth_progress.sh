# opt points=... targets=...: its progress on a terminal (script's
# pseudo-terminal) is a frame at each evaluation of the objective, and
# Ctrl-C keeps the best point so far.  Nothing depends on the machine's
# speed: the tests' hooks show every frame (KINESTAT_TEST_PROGRESS_MS=0)
# and raise SIGINT at the 4th poll (KINESTAT_TEST_INTERRUPT_AT=4).
. tests/lib.sh
need script
scratch opt_synth_progress
printf 'exec env KINESTAT_TEST_PROGRESS_MS=0 KINESTAT_TEST_INTERRUPT_AT=4 "%s" -v "%s" -e "%s" > "%s"\n' "$KSABS" "$VABS" \
  'opt points=front.N7.z targets=bump_steer_FL=0' "$T/prog.out" > "$T/prog.sh"
script -qec "sh $T/prog.sh" "$T/prog.tty" > /dev/null < /dev/null
tr '\r' '\n' < "$T/prog.tty" | sed -n 's/\x1b\[K$//p' | grep -a '%$' > "$T/prog.frames"
[ "$(grep -Eac '^opt: local run 1 of 5, [0-9]+ solves, objective [-0-9.e+]+ +[0-9]+%$' "$T/prog.frames")" = 3 ] ||
  fail "the progress: not three frames of the first local run: $(tr '\n' '|' < "$T/prog.frames")"
grep -Eq '^interrupted +Ctrl-C: the best point so far' "$T/prog.out" ||
  fail "the progress: the record of the interrupted run: $(head -c 300 "$T/prog.out")"

finish
