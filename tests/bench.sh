#!/bin/sh
# tests/bench.sh - every benchmark: the build/tests/bench_* programs, then whole
# processes timed here.  Prints figures; asserts nothing about time.
cd "$(dirname "$0")/.." || exit 1
# one core: the last one (core 0 takes more of the machine's interrupts here)
pin() { if command -v taskset >/dev/null 2>&1; then taskset -c "$(($(nproc) - 1))" "$@"; else "$@"; fi; }
for b in build/tests/bench_*; do
  case $b in *.c|*.h) continue;; esac
  [ -x "$b" ] || continue
  pin "$b"
done
# whole processes
now_ns() { date +%s%N; }
proc_ms() { # proc_ms RUNS CMD...: mean wall time of CMD in ms
  runs=$1; shift
  t0=$(now_ns); i=0
  while [ $i -lt "$runs" ]; do "$@" >/dev/null 2>&1; i=$((i + 1)); done
  t1=$(now_ns); echo "scale=3; ($t1 - $t0) / $runs / 1000000" | bc 2>/dev/null || echo "$(( (t1 - t0) / runs / 1000000 ))"
}
printf '%-48s %12s ms     (target 20 ms)\n' "process: kinestat -e 'analyze 3.0'" "$(proc_ms 50 build/kinestat -v vehicles/zhou2020.lua -e 'analyze 3.0')"
# kinestat -e 'corner 3.0' against a C program that does nothing, started
# the same way (the loop above), in alternating rounds so that both see the
# same machine; the ratio's target is 2: loading
# the vehicle and solving cost no more than starting a process does (what
# a start loads: tests/cli/startup_libs.sh)
if [ -x build/tests/nop ]; then
  tk=0; tn=0; r=0
  while [ $r -lt 10 ]; do
    t0=$(now_ns); i=0
    while [ $i -lt 10 ]; do build/kinestat -v vehicles/zhou2020.lua -e 'corner 3.0' >/dev/null 2>&1; i=$((i + 1)); done
    t1=$(now_ns); i=0
    while [ $i -lt 10 ]; do build/tests/nop >/dev/null 2>&1; i=$((i + 1)); done
    t2=$(now_ns)
    tk=$((tk + t1 - t0)); tn=$((tn + t2 - t1)); r=$((r + 1))
  done
  printf '%-48s %12s ms     (target -)\n' "process: kinestat -e 'corner 3.0'" "$(echo "scale=3; $tk / 100 / 1000000" | bc)"
  printf '%-48s %12s ms     (target -)\n' "process: a C program that does nothing" "$(echo "scale=3; $tn / 100 / 1000000" | bc)"
  printf '%-48s %12s x      (target 2 x)\n' "  kinestat -e 'corner 3.0' / doing nothing" "$(echo "scale=2; $tk / $tn" | bc)"
fi
for f in tests/bench.d/*.sh; do [ -f "$f" ] && . "$f"; done
exit 0
