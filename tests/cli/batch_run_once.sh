#!/bin/sh
# tests/cli/batch_run_once.sh - a failing `run SCRIPT` says its error once,
# with the traceback after it, in -e and in the workbench's lines (it said
# the traceback, then the message again); `kinestat -s` says it as before.
# And a Lua number that is NaN reaches a command as 'nan', never '-nan' (the
# C library's text for 0/0).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch batch_run_once
printf 'local function f() error("boom") end\nf()\n' > "$T/bad.lua"

# once_each: stderr has the message once, and then the traceback
once_each() {
  [ "$(grep -c 'bad\.lua:1: boom' /tmp/ks_err.$$)" = 1 ] || fail "$1: the error $(grep -c 'bad\.lua:1: boom' /tmp/ks_err.$$) times: $(err)"
  [ "$(grep -c '^stack traceback:$' /tmp/ks_err.$$)" = 1 ] || fail "$1: no traceback, or two: $(err)"
  awk '/boom/ { m = NR } /^stack traceback:/ { t = NR } /in main chunk/ { c = NR } END { exit !(m && t == m + 1 && c > t) }' \
    /tmp/ks_err.$$ || fail "$1: not the message, then its traceback: $(err)"
}
expect_exit 1 "$KS" -v "$V" -e "run $T/bad.lua"
expect_err_match "^kinestat: run $T/bad\.lua: $T/bad\.lua:1: boom$"
once_each "-e run"
expect_exit 1 sh -c "printf 'run %s\n' \"\$1\" | \"\$0\" \"\$2\"" "$KS" "$T/bad.lua" "$V"
expect_err_match "^kinestat: run $T/bad\.lua: $T/bad\.lua:1: boom$"
once_each "run in the workbench's lines"
expect_exit 1 "$KS" -v "$V" -s "$T/bad.lua"
expect_err_match "^kinestat: $T/bad\.lua:1: boom$"
once_each "-s"
# a script that succeeds is a record, as before
printf 'print("fine")\n' > "$T/good.lua"
expect_exit 0 "$KS" -v "$V" -e "run $T/good.lua"
expect_out_match '^fine$'
expect_out_match "^script +$T/good\.lua$"

# NaN as a command's word
expect_exit 1 "$KS" -v "$V" -e 'kinestat.corner(0/0)'
expect_err_match "corner: AY \(m/s\^2\) must be a finite number, not 'nan';"
grep -q -- '-nan' /tmp/ks_err.$$ && fail "0/0 is said as -nan: $(err)"
finish
