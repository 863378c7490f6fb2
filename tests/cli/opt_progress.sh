# opt in a real terminal (tmux): an optimisation that Ctrl-C stops, or that
# fails, ends its progress as every long run does, so that the next long
# run starts afresh: its progress from its own first step, and the tests'
# interrupt hook counting its own polls.  (cmd_opt returned from a failed
# or stopped run without ending it: the last frame stayed on the error's
# line, and the next run's polls were counted on from the opt's, so that an
# mc meant to stop at its 10th poll stopped at its 6th.)  Nothing here
# depends on the machine's speed: the tests' hooks (man/guide/contributing.md: the tests'
# hooks) show the progress at every poll (KINESTAT_TEST_PROGRESS_MS=0),
# stop the process once the opt's 3rd frame is drawn (KINESTAT_TEST_STOP_AT=3)
# for a real Ctrl-C, and raise SIGINT at the K-th poll of the first run that
# reaches one (KINESTAT_TEST_INTERRUPT_AT=K): one thread's mc polls after
# each 256 samples (parallel.c), so its K-th poll stops it after 256 K.
. tests/lib.sh
need tmux
. tests/tmux.sh

# stopped_opt NAME MODE CMD FRAME MESSAGE: Ctrl-C at the 4th poll of the opt
# CMD (the process stopped at its 3rd frame, FRAME), which then says
# MESSAGE; then an mc that the hook stops at its own 10th poll
stopped_opt() {
  name=$1 mode=$2 cmd=$3 frame=$4 message=$5
  args=; [ $mode = plain ] && args=--plain
  start $name KINESTAT_TEST_PROGRESS_MS=0 KINESTAT_TEST_STOP_AT=3 KINESTAT_TEST_INTERRUPT_AT=10
  wait_for 'kinestat> *$' "$mode: the prompt" || return
  wait_file "$tmp/$name.pid"; pid=$(cat "$tmp/$name.pid")
  keys "$cmd" Enter
  poll stopped "$pid" || fail "$mode, $cmd: the process did not stop at the 3rd frame"
  wait_for "$frame" "$mode, $cmd: the 3rd frame"
  keys C-c
  poll pending "$pid" 2 || fail "$mode, $cmd: Ctrl-C sent no SIGINT"
  kill -CONT "$pid"
  wait_for "$message" "$mode, $cmd: the interruption"
  if [ $mode = plain ]; then
    # the progress ended: the message has its line to itself
    grep -Ea "$message" "$tmp/screen" | grep -q "^kinestat: opt strut " ||
      fail "$mode, $cmd: the last frame stayed on the message's line: $(grep -Ea "$message" "$tmp/screen")"
  fi
  keys 'mc 100000 threads=1 seed=3 quantities=roll' Enter
  wait_for 'interrupted +after [0-9]+ of 100000 samples' "$mode, $cmd: the mc's interruption"
  grep -Eaq 'interrupted +after 2560 of 100000 samples' "$tmp/screen" ||
    fail "$mode, $cmd: the mc did not stop at its own 10th poll (2560 samples): $(grep -Ea 'interrupted +after [0-9]+ of' "$tmp/screen")"
  keys 'quit' Enter
  ended $name 0
}
# max K: a poll after each of the 73 local runs
for mode in plain dashboard; do
  stopped_opt $mode $mode 'opt strut front apply' 'opt strut front: front axle, max K: local run 3 of 73 +4%' \
    'front axle: interrupted after [0-9]+ evaluations'
done
# min roll: a poll after each cornering solve of BOBYQA (two before it, of
# the current and the max-K mounts)
stopped_opt roll plain 'opt strut both objective=roll 3' \
  'opt strut both objective=roll: min roll: run 1 of 2, 5 cornering solves, roll [0-9.]+ deg +[0-9]+%' \
  'min roll: interrupted after 6 cornering solves'

# an opt that fails after the front axle's 73 polls (the rear spring is off),
# then an mc that the hook stops at its own 80th poll
args=--plain
start failed KINESTAT_TEST_PROGRESS_MS=0 KINESTAT_TEST_INTERRUPT_AT=80
wait_for 'kinestat> *$' "failed: the prompt" && {
  keys 'spring RL off' Enter
  keys 'opt strut both' Enter
  wait_for 'the RL spring is off' "failed: the opt's failure"
  grep -a 'the RL spring is off' "$tmp/screen" | grep -q '^kinestat: opt strut both' ||
    fail "failed: the opt's last frame stayed on the message's line: $(grep -a 'RL spring is off' "$tmp/screen")"
  keys 'mc 100000 threads=1 seed=3 quantities=roll' Enter
  wait_for 'interrupted +after [0-9]+ of 100000 samples' "failed: the mc's interruption"
  grep -Eaq 'interrupted +after 20480 of 100000 samples' "$tmp/screen" ||
    fail "failed: the mc did not stop at its own 80th poll (20480 samples): $(grep -Ea 'interrupted +after' "$tmp/screen")"
  keys 'undo' Enter
  keys 'quit' Enter
  ended failed 0
}
finish
