#!/bin/sh
# tests/cli/defect06_tostring_loop.sh - a __tostring that loops, while a Lua
# line's result is printed, is stopped by Ctrl-C (printing runs under the
# interrupt hook, as the line itself), and the workbench goes on.  The
# __tostring says it has started before it loops: one SIGINT then stops it,
# whenever it comes; bounded by a watchdog.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
trap '' PIPE
scratch defect06
mkfifo "$T/in"
"$KS" "$V" < "$T/in" > "$T/out" 2> "$T/err" &
pid=$!
( sleep 60; kill -KILL $pid 2>/dev/null ) & watchdog=$!
exec 3> "$T/in"
printf '%s\n' 'setmetatable({}, {__tostring = function() io.stdout:write("looping\n"); io.stdout:flush(); while true do end end})' >&3
wait_for '^looping$' "the __tostring" "$T/out"
kill -s INT $pid
wait_for 'interrupted' "the interruption" "$T/err"
printf 'print("alive")\n' >&3 2>/dev/null
exec 3>&-
wait $pid; rc=$?
kill $watchdog 2>/dev/null
[ "$rc" = 137 ] && fail "the looping __tostring hung the workbench"
grep -q 'interrupted!' "$T/err" || fail "no interrupt message: $(cat "$T/err")"
grep -q '^alive$' "$T/out" || fail "the workbench did not go on: $(cat "$T/out")"
[ "$rc" = 1 ] || fail "exit status $rc, want 1 (a line failed)"
finish
