# The Makefile: the user's CPPFLAGS on every compile, LDFLAGS and LDLIBS on
# every link; header dependencies from the compiler (-MMD -MP), none written
# by hand, so that a changed header rebuilds the files that include it and
# no others; the sanitizer builds out of tree.  (make -n: nothing is built.)
. tests/lib.sh
T=$(mktemp -d /tmp/ks_make.XXXXXX)
trap 'rm -rf "$T"' EXIT
mk() { make --no-print-directory -n "$@" 2>&1; }
mk -B kinestat tests/unit_core tests/bench_plot CPPFLAGS=-DKS_MARK LDFLAGS=-Wl,-O1 LDLIBS=-lrt > "$T/all"
grep -E '^cc ' "$T/all" > "$T/cc"
[ "$(grep -c ' -c ' "$T/cc")" -ge 28 ] || fail "fewer than 28 compiles in make -B: $(head -c 300 "$T/all")"
grep ' -c ' "$T/cc" | grep -v -- '-DKS_MARK' | head -1 | grep . && fail "a compile without CPPFLAGS"
grep ' -c ' "$T/cc" | grep -v -- '-MMD -MP' | head -1 | grep . && fail "a compile without -MMD -MP"
grep -v ' -c ' "$T/cc" > "$T/links"
[ "$(wc -l < "$T/links")" = 3 ] || fail "want 3 links (kinestat, unit_core, bench_plot): $(cat "$T/links")"
grep -v -- '-Wl,-O1' "$T/links" | head -1 | grep . && fail "a link without LDFLAGS"
grep -v -- '-lrt' "$T/links" | head -1 | grep . && fail "a link without LDLIBS"
grep -Eq '^[^#]*\.o *:.*\.h' Makefile && fail "hand-written header dependencies in the Makefile: $(grep -E '^[^#]*\.o *:.*\.h' Makefile)"
# a header changed: what includes it is rebuilt, nothing else
[ -f src/chart.d ] || fail "no src/chart.d: the compiler writes no dependencies"
mk -W src/chart.h kinestat > "$T/rows"
for c in $(grep -l '#include "chart.h"' src/*.c); do
  grep -q -- "-c -o src/$(basename "$c" .c).o $c" "$T/rows" || fail "src/chart.h changed: $c is not rebuilt"
done
grep -q 'src/status\.c' "$T/rows" && fail "src/chart.h changed: src/status.c is rebuilt"
mk -W tests/check.h tests/unit_core tests/unit_opt > "$T/check"
[ "$(grep -c '^cc .* -o tests/unit_' "$T/check")" = 2 ] || fail "tests/check.h changed: the unit tests are not rebuilt: $(cat "$T/check")"
grep -q -- ' -c ' "$T/check" && fail "tests/check.h changed: an object is rebuilt"
# linked at a fixed address unless PIE=1 (README, Speed), the user's
# CFLAGS and LDFLAGS after ours (out of tree: the tree's own build stays)
grep -E '^cc ' "$T/all" | grep -v -- '-fno-pie' | head -1 | grep . && fail "a compile or link without -fno-pie"
grep -- '-no-pie' "$T/links" | grep -v -- '-no-pie .*-Wl,-O1' | head -1 | grep . && fail "a link whose LDFLAGS come before -no-pie"
[ "$(grep -c -- '-no-pie -Wl,-z,relro,-z,now' "$T/links")" = 3 ] || fail "a link without -no-pie and full RELRO: $(cat "$T/links")"
mk -B O=build/pie/ PIE=1 build/pie/kinestat > "$T/pie"
grep -E '^cc .* -c ' "$T/pie" | grep -v -- '-fPIE' | head -1 | grep . && fail "PIE=1: a compile without -fPIE"
grep -Eq '^cc .* -pie .* -o build/pie/kinestat ' "$T/pie" || fail "PIE=1: the link is not -pie: $(grep -- '-o build/pie/kinestat' "$T/pie")"
grep -q -- '-fno-pie\|-no-pie' "$T/pie" && fail "PIE=1: -fno-pie or -no-pie in the build"
# the sanitizer build: its own objects under build/asan/, with SANFLAGS
mk -B O=build/asan/ SANFLAGS=-fsanitize=address build/asan/kinestat > "$T/asan"
grep -E '^cc .* -c ' "$T/asan" | grep -v -- '-fsanitize=address .*-o build/asan/src/' | head -1 | grep . &&
  fail "a sanitizer compile outside build/asan/ or without SANFLAGS"
grep -Eq '^cc .*-fsanitize=address.* -o build/asan/kinestat ' "$T/asan" || fail "the sanitizer link: $(grep -- '-o build/asan/kinestat' "$T/asan")"
finish
