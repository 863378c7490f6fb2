#!/bin/sh
# tests/cli/repl_src.sh - the front ends carry no dead code: every function
# the dashboard (tui.h) and the front-end header (frontend.h) declare is used
# outside the file that defines it, and the front ends read the monotonic
# clock in one place (fe_now_ms in main.c).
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
n=$(cat src/front/main.c src/front/output.c src/front/repl.c src/front/tui.c src/front/lua_api.c | grep -c 'CLOCK_MONOTONIC')
[ "$n" = 1 ] || fail "the front ends read CLOCK_MONOTONIC in $n places (want 1: fe_now_ms)"
grep -n 'now_ms(void)' src/front/repl.c src/front/tui.c && fail "a clock helper of its own in repl.c or tui.c"
finish
