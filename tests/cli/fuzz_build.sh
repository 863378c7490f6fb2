#!/bin/sh
# tests/cli/fuzz_build.sh - the fuzz build (make fuzz-build; make fuzz and
# make check run it): every object of the core and the command layer is
# compiled by clang into build/fuzz/ with libFuzzer's coverage, ASan and
# UBSan (none in the tree's own objects), and each target of tests/fuzz
# links libFuzzer's main with them; the front ends (readline, curses) are
# not in it.  (make -n: nothing is built.)
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch fuzz_build
make --no-print-directory -n -B fuzz-build > "$T/all" 2>&1 || fail "make -n fuzz-build: $(tail -n 3 "$T/all")"
grep -E '^clang .* -c ' "$T/all" > "$T/cc"
[ "$(wc -l < "$T/cc")" -ge 30 ] || fail "fewer than 30 clang compiles: $(head -c 300 "$T/all")"
grep -v -- '-fsanitize=fuzzer-no-link,address,undefined .* -c -o build/fuzz/src/' "$T/cc" | head -n 1 | grep . &&
  fail "a fuzz compile outside build/fuzz/ or without the sanitizers"
grep -Eq -- '-o build/fuzz/src/front/' "$T/cc" && fail "a front end in the fuzz build"
for t in vehicle cmdline; do
  grep -Eq "^clang .*-fsanitize=fuzzer .*-o build/fuzz/fuzz_$t tests/fuzz/fuzz_$t\.c build/fuzz/libkscmd\.a build/fuzz/libkinestat\.a" "$T/all" ||
    fail "no link of build/fuzz/fuzz_$t with libFuzzer and the fuzz build's libraries"
done
# the runner refuses what it does not know
expect_exit 2 sh tests/fuzz/run sometimes vehicle
expect_err_match '^usage: tests/fuzz/run fuzz\|check TARGET\.\.\.$'
finish
