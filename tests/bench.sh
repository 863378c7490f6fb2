#!/bin/sh
# tests/bench.sh - every benchmark: the tests/bench_* programs, then whole
# processes timed here.  Prints figures; asserts nothing about time.
cd "$(dirname "$0")/.." || exit 1
for b in tests/bench_*; do
  case $b in *.c|*.h) continue;; esac
  [ -x "$b" ] || continue
  # one core: the last one (core 0 takes more of the machine's interrupts here)
  if command -v taskset >/dev/null 2>&1; then taskset -c "$(($(nproc) - 1))" "$b"; else "$b"; fi
done
# whole processes
proc_ms() { # proc_ms RUNS CMD...: mean wall time of CMD in ms
  runs=$1; shift
  t0=$(date +%s%N); i=0
  while [ $i -lt "$runs" ]; do "$@" >/dev/null 2>&1; i=$((i + 1)); done
  t1=$(date +%s%N); echo "scale=3; ($t1 - $t0) / $runs / 1000000" | bc 2>/dev/null || echo "$(( (t1 - t0) / runs / 1000000 ))"
}
printf '%-48s %12s ms     (target 20 ms)\n' "process: kinestat -e 'analyze 3.0'" "$(proc_ms 50 ./kinestat -v vehicles/zhou2020.lua -e 'analyze 3.0')"
for f in tests/bench.d/*.sh; do [ -f "$f" ] && . "$f"; done
exit 0
