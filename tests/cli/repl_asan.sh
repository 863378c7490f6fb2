#!/bin/sh
# tests/cli/repl_asan.sh - kinestat built with AddressSanitizer (in
# tests/out/asan, from the working tree, incrementally): no leak on any way
# out of main (--help, --version, --help-roff, a bad option, a vehicle that
# does not load), none when a Lua call to a command fails while its words are
# gathered (tests/lua/api_words.lua), no use of a freed vehicle object
# (tests/lua/api_gone.lua), and the Lua API and the line mode clean.
# Skipped (exit 77, as tests/run counts it) where the compiler cannot build with the sanitizer or
# LeakSanitizer cannot run.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
top=$(pwd)
tmp=$(mktemp -d /tmp/ks_asan.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
export HOME="$tmp" KINESTAT_HISTORY="$tmp/history" KINESTAT_INIT=
SAN="-O1 -g -fsanitize=address -fno-omit-frame-pointer"
cc=${CC:-cc}

# can this machine build and run a leak check at all?
printf '#include <stdlib.h>\nvoid *volatile keep;\nint main(void) { keep = malloc(7); keep = 0; return 0; }\n' > "$tmp/leak.c"
if ! $cc $SAN -o "$tmp/leak" "$tmp/leak.c" 2>/dev/null; then
  echo "skip: $cc cannot build with -fsanitize=address"; exit 77
fi
if ASAN_OPTIONS=detect_leaks=1 "$tmp/leak" 2>/dev/null; then
  echo "skip: LeakSanitizer does not run here"; exit 77
fi

# the build: the sources as they are, times kept so that make redoes only what changed
b=tests/out/asan
mkdir -p "$b/src" "$b/lua"
cp -p Makefile "$b/"
cp -p src/*.c src/*.h "$b/src/"
cp -p lua/*.lua "$b/lua/"
make -s -C "$b" -j4 kinestat CFLAGS="$SAN" > "$tmp/build" 2>&1 || { fail "the ASan build failed: $(grep -m3 error "$tmp/build")"; finish; exit 1; }
ASAN="$top/$b/kinestat"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:exitcode=99

# every way out of main frees what it took: the status is the program's own
for args in "--help" "-h" "--version" "--help-roff" "-v" "--no-such-option" "$V $V" \
            "no/such/vehicle.lua" "-v no/such/vehicle.lua -e help" "$V -e help" "-e quit -s tests/lua/api.lua"; do
  # shellcheck disable=SC2086
  "$ASAN" $args > "$tmp/out" 2> "$tmp/err" < /dev/null; st=$?
  grep -q 'Sanitizer' "$tmp/err" && fail "kinestat $args: $(grep -m1 -A4 'ERROR: ' "$tmp/err")"
  [ $st = 99 ] && fail "kinestat $args: the sanitizer's exit status"
done

# the Lua API: failing calls leak nothing, freed vehicle objects are refused
for t in tests/lua/api.lua tests/lua/api_words.lua tests/lua/api_gone.lua; do
  "$ASAN" -v "$V" -s "$t" > "$tmp/out" 2> "$tmp/err" < /dev/null; st=$?
  [ $st = 0 ] || fail "$t under ASan: status $st: $(grep -m1 -A6 'ERROR: \|kinestat: ' "$tmp/err")"
done

# line mode: long lines, a Lua error, quit from Lua, the end of input
x=$(head -c 20000 /dev/zero | tr '\0' x)
printf -- '-- %s\nerror("boom")\ncorner 3\nkinestat.quit()\nprint("never")\n' "$x" |
  "$ASAN" "$V" > "$tmp/out" 2> "$tmp/err"; st=$?
[ $st = 1 ] || fail "line mode under ASan: status $st, want 1: $(grep -m1 -A6 'ERROR: ' "$tmp/err")"
grep -q 'Sanitizer' "$tmp/err" && fail "line mode under ASan: $(grep -m1 -A6 'ERROR: ' "$tmp/err")"
finish
