# sweep in a real terminal (tmux): a long sweep shows its progress, Ctrl-C
# stops it with the model unchanged, the finished rows kept (export sweep
# writes them), and the workbench goes on; in the line mode and in the
# dashboard.  Nothing here depends on the machine's speed: the tests' hooks
# (man/guide/contributing.md: the tests' hooks) show the progress at every step
# (KINESTAT_TEST_PROGRESS_MS=0) and stop the process once the 4th step's
# is drawn (KINESTAT_TEST_STOP_AT=4); the test reads that frame, types
# Ctrl-C, waits until the SIGINT is pending and lets the process go on: the
# sweep ends at its next step, the 5th.
. tests/lib.sh
need tmux
. tests/tmux.sh
# 10001 steps on one thread: a poll after each 156 (parallel.c), the k-th at
# z = 600 + 0.015 * 156 k
for mode in plain dashboard; do
  args=; [ $mode = plain ] && args=--plain
  start $mode KINESTAT_TEST_PROGRESS_MS=0 KINESTAT_TEST_STOP_AT=4
  wait_for 'kinestat> *$' "$mode: the prompt" || continue
  wait_file "$tmp/$mode.pid"; pid=$(cat "$tmp/$mode.pid")
  keys 'kinestat.sweep("front.N3", "z", 600, 750, 0.015, "corner", {threads = 1})' Enter
  poll stopped "$pid" || fail "$mode: the process did not stop at the 4th step"
  # the 4th frame: 624 of 10001 steps done, the next at 609.36 mm
  wait_for 'what-if at 609\.36 mm +6%' "$mode: the sweep's progress at the 4th step"
  grep -q 'what-if at 61[0-9]' "$tmp/screen" && fail "$mode: a frame past the 4th step: $(grep 'what-if' "$tmp/screen")"
  keys C-c
  poll pending "$pid" 2 || fail "$mode: Ctrl-C sent no SIGINT"
  kill -CONT "$pid"
  wait_for 'interrupted' "$mode: the interruption"
  keys "export sweep $tmp/kept.csv" Enter
  wait_for 'rows +780' "$mode: the 780 finished rows kept"
  [ "$(wc -l < "$tmp/kept.csv")" = 781 ] || fail "$mode: export sweep: $(wc -l < "$tmp/kept.csv") lines, want 781"
  [ "$(sed -n 2p "$tmp/kept.csv" | cut -d, -f1)" = 600 ] || fail "$mode: the kept rows do not start at z = 600"
  awk -F, 'END { exit !($1 > 611.684 && $1 < 611.686) }' "$tmp/kept.csv" ||
    fail "$mode: the last kept row is not z = 611.685: $(tail -n 1 "$tmp/kept.csv")"
  keys 'r = kinestat.sweep("FL.N3", "z", 672, 672, 1); print(string.format("K_FL at %g: %.3f", r.rows[1].z_mm, r.rows[1].K_FL_N_per_mm))' Enter
  wait_for 'K_FL at 672: 22\.187' "$mode: the model unchanged (K FL 22.187 at N3 z 672)"
  keys 'quit' Enter
  ended $mode 0
done
finish
