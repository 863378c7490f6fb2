# The sanitizer pass catches what it is there for (tests/sanitize runs this
# first): the binary under test is built with the sanitizers, and programs
# built with the pass's SANFLAGS that overflow a signed int (UBSan), overflow
# a heap buffer (ASan) and leak (LeakSanitizer) each exit 86, the status the
# pass gives the sanitizers, with a report of it where tests/run looks.
. tests/lib.sh
[ -n "$KS_SANLOG" ] || { echo "     FAIL: run by tests/sanitize only (KS_SANLOG is not set)"; exit 1; }
T=$(mktemp -d /tmp/ks_san.XXXXXX)
trap 'rm -rf "$T"' EXIT
grep -q __ubsan_handle "$KS" || fail "$KS is not built with UBSan"
if [ "$KS_SANMODE" = asan ]; then
  grep -q __asan_init "$KS" || fail "$KS is not built with ASan"
  # GCC's shared libubsan beside ASan writes to stderr, not to log_path
  ldd "$KS" | grep -q 'libubsan\.so' && fail "$KS is linked with the shared libubsan: its reports would not reach $KS_SANLOG"
fi
# planted NAME REGEX CODE: a program of CODE exits 86, its report matches REGEX
planted() {
  printf '#include <limits.h>\n#include <stdlib.h>\n%s\n' "$3" > "$T/$1.c"
  $CC $SANFLAGS -O0 -o "$T/$1" "$T/$1.c" 2> "$T/$1.err" || { fail "$1 does not build: $(cat "$T/$1.err")"; return; }
  "$T/$1" 2> "$T/$1.err"
  rc=$?
  [ $rc = 86 ] || fail "$1: exit $rc, want 86 (the sanitizer's): $(head -c 300 "$T/$1.err")"
  cat "$KS_SANLOG"/* > "$T/$1.report" 2> /dev/null
  rm -f "$KS_SANLOG"/*
  grep -Eq -- "$2" "$T/$1.report" || fail "$1: no report /$2/ in $KS_SANLOG: $(head -c 300 "$T/$1.report")"
}
planted overflow 'runtime error: signed integer overflow' \
  'int main(int argc, char **argv) { (void)argv; int x = INT_MAX - 1 + argc; return x + argc > 0; }'
if [ "$KS_SANMODE" = asan ]; then
  planted heap 'ERROR: AddressSanitizer: heap-buffer-overflow' \
    'int main(int argc, char **argv) { (void)argv; char *p = malloc(8); p[7 + argc] = 1; free(p); return 0; }'
  if [ "$KS_LEAKS" = 1 ]; then
    planted leak 'ERROR: LeakSanitizer: detected memory leaks' \
      'void *volatile keep; int main(void) { keep = malloc(7); keep = 0; return 0; }'
  elif finish; then
    echo "skipped: LeakSanitizer does not run here: leaks are not checked"; exit 77
  fi
fi
finish
