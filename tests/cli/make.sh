# The Makefile: everything it makes goes under build/ (the objects beside
# their sources' places, the libraries, the program, the unit tests and
# benchmarks, the generated vocabulary and man page), none of it in src/ or
# tests/, and make -n writes nothing; the user's CPPFLAGS on every compile,
# LDFLAGS and LDLIBS on every link; header dependencies from the compiler
# (-MMD -MP), none written by hand, so that a changed header rebuilds the
# files that include it and no others; the sanitizer builds in their own
# folders; a missing library is named.  (make -n: nothing is built.)
. tests/lib.sh
T=$(mktemp -d /tmp/ks_make.XXXXXX)
trap 'rm -rf "$T"' EXIT
mk() { make --no-print-directory -n "$@" 2>&1; }
# make -n writes no file (no stamp is made while the Makefile is read)
touch "$T/mark"
mk -B all tests > /dev/null
mk -B O=build/pie/ PIE=1 PREFIX=/elsewhere build/pie/kinestat > /dev/null
new=$(find . -newer "$T/mark" -type f -not -path './.git/*' | head -n 5)
[ -z "$new" ] || fail "make -n wrote files: $new"
# no build product in the tree's sources (the normal build has been made)
[ -x build/kinestat ] || fail "no build/kinestat after make"
elves=$(find src tests lua man scripts vehicles -type f -size +0 -exec sh -c 'head -c 4 "$1" | grep -q ELF && echo "$1"' _ {} \; | head -n 5)
[ -z "$elves" ] || fail "programs built into the tree: $elves"
products=$(find src tests lua man scripts vehicles -type f \( -name '*.o' -o -name '*.a' -o -name '*.d' -o -name '*.flags' \
  -o -name '*.luac' -o -name 'vocab_*.c' -o -name 'kinestat.1' \) | head -n 5)
[ -z "$products" ] || fail "build products in the tree: $products"
mk -B build/kinestat build/tests/unit_core build/tests/bench_plot CPPFLAGS=-DKS_MARK LDFLAGS=-Wl,-O1 LDLIBS=-lrt > "$T/all"
grep -E '^cc ' "$T/all" > "$T/cc"
[ "$(grep -c ' -c ' "$T/cc")" -ge 28 ] || fail "fewer than 28 compiles in make -B: $(head -c 300 "$T/all")"
grep ' -c ' "$T/cc" | grep -v -- '-DKS_MARK' | head -1 | grep . && fail "a compile without CPPFLAGS"
grep ' -c ' "$T/cc" | grep -v -- '-MMD -MP' | head -1 | grep . && fail "a compile without -MMD -MP"
grep ' -c ' "$T/cc" | grep -v -- ' -o build/src/\(core\|cmd\|front\)/' | head -1 | grep . && fail "a compile whose object is not under build/src/"
grep -v ' -c ' "$T/cc" > "$T/links"
[ "$(wc -l < "$T/links")" = 3 ] || fail "want 3 links (kinestat, unit_core, bench_plot): $(cat "$T/links")"
grep -v -- '-Wl,-O1' "$T/links" | head -1 | grep . && fail "a link without LDFLAGS"
grep -v -- '-lrt' "$T/links" | head -1 | grep . && fail "a link without LDLIBS"
grep -Eq -- '-o build/tests/unit_core ' "$T/links" && grep -Eq -- '-o build/tests/bench_plot ' "$T/links" ||
  fail "the unit test and the benchmark are not built under build/tests/: $(cat "$T/links")"
grep -Eq '^[^#]*\.o *:.*\.h' Makefile && fail "hand-written header dependencies in the Makefile: $(grep -E '^[^#]*\.o *:.*\.h' Makefile)"
# a header changed: what includes it is rebuilt, nothing else
[ -f build/src/cmd/chart_record.d ] || fail "no build/src/cmd/chart_record.d: the compiler writes no dependencies"
mk -W src/cmd/chart_record.h build/kinestat > "$T/rows"
for c in $(grep -l '#include "chart_record.h"' src/*/*.c); do
  o=build/${c%.c}.o
  grep -q -- "-c -o $o $c" "$T/rows" || fail "src/cmd/chart_record.h changed: $c is not rebuilt"
done
grep -q 'src/core/status\.c' "$T/rows" && fail "src/cmd/chart_record.h changed: src/core/status.c is rebuilt"
mk -W tests/check.h build/tests/unit_core build/tests/unit_opt > "$T/check"
[ "$(grep -c '^cc .* -o build/tests/unit_' "$T/check")" = 2 ] || fail "tests/check.h changed: the unit tests are not rebuilt: $(cat "$T/check")"
grep -q -- ' -c ' "$T/check" && fail "tests/check.h changed: an object is rebuilt"
# linked at a fixed address unless PIE=1 (the guide's Speed), the user's
# CFLAGS and LDFLAGS after ours (in a folder of its own: the normal build stays)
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
# a library that pkg-config does not know is named, with what to do
mkdir "$T/pc"
printf 'Name: x\nDescription: x\nVersion: 1\n' > "$T/pc/empty.pc"
PKG_CONFIG_LIBDIR="$T/pc" make --no-print-directory O="$T/b/" "$T/b/src/core/status.o" > "$T/missing" 2>&1 &&
  fail "a build without its libraries went on: $(tail -n 3 "$T/missing")"
for p in lua5.4 readline ncursesw lapacke nlopt json-c; do
  grep -q "^$p is missing: run make deps" "$T/missing" || fail "a missing $p is not named: $(head -c 400 "$T/missing")"
done
grep -q 'No such file' "$T/missing" && fail "a missing library shows as a missing header: $(head -c 300 "$T/missing")"
finish
