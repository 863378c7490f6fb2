# tests/lib.sh - helpers for the black-box command tests (sourced).
# KS is the binary under test; each test file is a shell script that exits 0
# when every check passed and prints "FAIL ..." lines otherwise.
# (tests/run sets KS to the sanitizer build in the sanitizer pass.)
KS=${KS:-build/kinestat}
V=${V:-vehicles/zhou2020.lua}
fails=0
# absolute paths, for tests that change directory (exported: the tests' Lua reads them)
KSABS=$(cd "$(dirname "$KS")" && pwd)/$(basename "$KS")
VABS=$(cd "$(dirname "$V")" && pwd)/$(basename "$V")
export KS KSABS
# a vehicle or design file's limits are its instructions and its memory: no
# wall clock, which a slow or loaded machine (or the sanitizers) could meet
# first (the one test of the clock sets it back: defect03_wall_clock.sh)
export KINESTAT_TEST_LOAD_MS=0
# need TOOL...: the one skip policy: without TOOL on PATH the test is skipped
# (exit 77, which tests/run counts as skipped, never as passed)
need() { for t; do command -v "$t" >/dev/null 2>&1 || { echo "skipped: $t is not installed"; exit 77; }; done; }
# ks_lua [ARGS...] <<'LUA' ... LUA: a check written in Lua, run by the binary
# under test as a study (kinestat -s: Lua 5.4, its standard library and the
# kinestat module); its status is the chunk's (an error or os.exit(false): 1)
ks_lua() { "$KS" -s /dev/stdin "$@"; }
mode() { stat -c %a "$1"; }
# line_of FILE ERE: the number of the first line of the Lua file FILE whose
# code (the line without its -- comment) matches ERE (a vehicle file's
# message names the line of the field at fault)
line_of() { awk -v re="$2" '{ c = $0; sub(/--.*/, "", c) } c ~ re { print NR; exit }' "$1"; }
# scratch NAME: a temporary folder $T, removed at exit, as HOME (so that no
# test touches the user's history or configuration)
scratch() { T=$(mktemp -d "/tmp/ks_$1.XXXXXX"); trap 'rm -rf "$T"' EXIT
  export HOME="$T" KINESTAT_HISTORY="$T/history"; }
mkdir -p build/tests/out
fail() { echo "     FAIL: $*"; fails=$((fails + 1)); }
# expect_exit CODE CMD... : run CMD, compare exit status
expect_exit() { want=$1; shift; "$@" >/tmp/ks_out.$$ 2>/tmp/ks_err.$$; got=$?
  [ "$got" = "$want" ] || fail "exit $got, want $want: $* (stderr: $(head -c 300 /tmp/ks_err.$$))"; }
out() { cat /tmp/ks_out.$$; }
# unwrap [FILE]: a table with each wrapped text on one line again (its
# continuation rows, from column 34 under the text, joined to the row above)
unwrap() {
  awk 'NR > 1 && substr($0, 1, 33) ~ /^ +$/ && length(substr($0, 1, 33)) == 33 && substr($0, 34, 1) ~ /[^ ]/ {
    prev = prev " " substr($0, 34); next }
    NR > 1 { print prev } { prev = $0 } END { if (NR) print prev }' "$@"
}
err() { cat /tmp/ks_err.$$; }
# expect_err_match REGEX : stderr of the last expect_exit matches
expect_err_match() { grep -Eq -- "$1" /tmp/ks_err.$$ || fail "stderr does not match /$1/: $(head -c 300 /tmp/ks_err.$$)"; }
expect_out_match() { grep -Eq -- "$1" /tmp/ks_out.$$ || fail "stdout does not match /$1/: $(head -c 300 /tmp/ks_out.$$)"; }
# expect_refused REGEX ARGS...: kinestat -v $V ARGS... exits 1 with a message matching REGEX
expect_refused() { re=$1; shift; expect_exit 1 "$KS" -v "$V" "$@"; expect_err_match "$re"; }
# poll CMD...: run CMD until it succeeds, every 0.1 s, at most about 30 s
# (a machine four times slower than ours, and loaded, is still far inside
# it); CMD's last status.  What a test waits for is a condition that must
# come, never a delay.
poll() { i=0; until "$@"; do [ $i -ge 300 ] && return 1; sleep 0.1; i=$((i + 1)); done; }
# wait_for REGEX [WHAT [FILE]]: poll until a line of FILE matches REGEX or,
# without FILE, a line of the tmux pane's screen (screen, tests/tmux.sh,
# the last one seen in $tmp/screen); 0, or a failure that names WHAT and
# shows what was there, and 1
wait_for() {
  f=${3:-$tmp/screen}
  poll seen_in "$1" "$3" && return 0
  fail "${2:-the screen} never showed /$1/; it was:"; cat -v "$f" 2>/dev/null | tail -n 60 | sed 's/^/     | /'
  return 1
}
seen_in() { [ -n "$2" ] || screen > "$tmp/screen" 2>/dev/null; grep -Eaq -- "$1" "${2:-$tmp/screen}" 2>/dev/null; }
# (Linux) process PID is stopped (SIGSTOP: a test hook's, man/guide/contributing.md); signal
# number N is pending for it (sent, not yet handled: it will be, before the
# process runs on)
stopped() { [ "$(sed 's/.*) //; s/ .*//' "/proc/$1/stat" 2>/dev/null)" = T ]; }
pending() { m=$(sed -n 's/^ShdPnd:[[:space:]]*//p' "/proc/$1/status" 2>/dev/null); [ -n "$m" ] && [ $((0x$m >> ($2 - 1) & 1)) = 1 ]; }
finish() { rm -f /tmp/ks_out.$$ /tmp/ks_err.$$; [ "$fails" = 0 ]; }
