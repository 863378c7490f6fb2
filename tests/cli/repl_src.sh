#!/bin/sh
# tests/cli/repl_src.sh - the front ends carry no dead code: every function
# the dashboard (tui.h) and the front-end header (frontend.h) declare is used
# outside the file that defines it, and the program reads the monotonic
# clock in one place (ks_now_ms in src/core/clock.c): the front ends'
# timings and the vehicle-file sandbox's time limit alike.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
for h in src/front/tui.h src/front/frontend.h; do
  for f in $(sed -n 's/^[a-z][a-z_ ]*[ *]\([a-z_][a-z_0-9]*\)(.*/\1/p' "$h"); do
    def=$(grep -l "^[a-z].*[ *]$f(" src/*/*.c | head -1)
    [ -n "$def" ] || { fail "$h declares $f, which no file defines"; continue; }
    users=$(grep -lw "$f" src/*/*.c | grep -v "^$def\$")
    [ -n "$users" ] || fail "$h declares $f, which nothing outside $def uses"
  done
done
[ -f src/core/clock.c ] || fail "no src/core/clock.c"
n=$(cat src/*/*.c src/*/*.h | grep -c 'CLOCK_MONOTONIC')
w=$(grep -c 'CLOCK_MONOTONIC' src/core/clock.c)
[ "$n" = 1 ] && [ "$w" = 1 ] ||
  fail "the program reads CLOCK_MONOTONIC in $n places, $w of them in src/core/clock.c (want 1: ks_now_ms): $(grep -ln CLOCK_MONOTONIC src/*/*.[ch])"
grep -n 'now_ms(void)' src/*/*.c | grep -v '^src/core/clock\.c:' && fail "a clock helper of its own beside ks_now_ms"
finish
