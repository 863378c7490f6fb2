#!/bin/sh
# tests/cli/sandbox.sh - vehicle files are data: a file that runs a program,
# opens a file, loads code or loops forever is refused with a clear message
# and exit status 1 in batch mode (an error line in the workbench), and
# nothing happens on the machine (the marker files never appear).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
tmp=$(mktemp -d /tmp/ks_sandbox.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
M=$tmp/marker
# evil NAME LUA: a vehicle file that does LUA, then returns the paper's vehicle
evil() {
  { printf '%s\n' "$2"; cat "$V"; } > "$tmp/$1.lua"
}
# refused NAME REGEX: batch load fails with exit 1, the message matches, no marker
refused() {
  rm -f "$M"
  expect_exit 1 timeout 60 "$KS" -v "$tmp/$1.lua" -e 'show vehicle'
  expect_err_match "$2"
  [ -e "$M" ] && fail "$1: the marker file was created"
  [ "$(out)" = "" ] || fail "$1: printed a result"
}
evil os_execute "os.execute('touch $M')"
refused os_execute "'os' is not available in a vehicle file"
evil io_open "local f = io.open('$M', 'w'); f:write('x'); f:close()"
refused io_open "'io' is not available in a vehicle file"
evil io_popen "io.popen('touch $M')"
refused io_popen "'io' is not available"
evil require "require('os').execute('touch $M')"
refused require "'require' is not available"
evil load_string "load(\"os.execute('touch $M')\")()"
refused load_string "'load' is not available"
evil dofile "dofile('/dev/null')"
refused dofile "'dofile' is not available"
evil loadfile "loadfile('/dev/null')"
refused loadfile "'loadfile' is not available"
evil debug "debug.sethook()"
refused debug "'debug' is not available"
evil package "package.loadlib('libc.so.6', 'system')"
refused package "'package' is not available"
evil collect "collectgarbage('stop')"
refused collect "'collectgarbage' is not available"
# through the string metatable: no way back to the full libraries
evil strmeta "local s = getmetatable('').__index; assert(rawget(s, 'dump') == nil and rawget(s, 'find') == nil); os.exit(3)"
refused strmeta "'os' is not available|assertion failed"
# hanging: a plain loop, a loop that catches the limit with pcall, a
# pattern that backtracks forever, a finalizer that loops, a memory bomb
evil loop "while true do end"
refused loop "runs too long"
evil pcall_loop "while true do pcall(function() while true do end end) end"
refused pcall_loop "runs too long"
evil pattern "string.find(('a'):sub(1, 1), '.-.-.-.-.-.-.-.-b')"
refused pattern "'find' is not available in a vehicle file"
evil pattern2 "local s = 'a'; for i = 1, 14 do s = s .. s end; s:find('.-.-.-.-.-.-.-.-b')"
refused pattern2 "'find' is not available in a vehicle file"
evil tmove "table.move({}, 1, 1e12, 1, {})"
refused tmove "'move' is not available in a vehicle file"
evil strrep "local s = ('x'):rep(1e9)"
refused strrep "'rep' is not available in a vehicle file"
evil gc_loop "setmetatable({}, {__gc = function() while true do end end})"
refused gc_loop "'__gc' is not available in a vehicle file"
evil memory "local s = 'x'; for i = 1, 40 do s = s .. s end"
refused memory "too much memory|not enough memory"
evil memory_pcall "local t = {}; while true do pcall(function() local s = 'x'; for i = 1, 40 do s = s .. s; t[#t + 1] = s end end) end"
refused memory_pcall "too much memory|not enough memory|runs too long"
# a file that returns a table of its own with a trap in a metatable
printf '%s\n' "return setmetatable({where = 'x'}, {__index = function() while true do end end})" > "$tmp/meta.lua"
expect_exit 1 timeout 60 "$KS" -v "$tmp/meta.lua" -e 'show vehicle'
[ $got = 124 ] && fail "meta: an __index trap hangs the loader"
printf '%s\n' "return setmetatable({where = 'x'}, {__index = function() error('boom') end})" > "$tmp/meta2.lua"
expect_exit 1 timeout 60 "$KS" -v "$tmp/meta2.lua" -e 'show vehicle'

# in the workbench (line mode): an error line, the session goes on, the model intact
rm -f "$M"
printf 'load %s\nprint("K=" .. kinestat.show("corners").corners.FL.K)\nquit\n' "$tmp/os_execute.lua" > "$tmp/in"
"$KS" -v "$V" < "$tmp/in" > "$tmp/out" 2> "$tmp/err"
grep -q "'os' is not available in a vehicle file" "$tmp/err" || fail "workbench: no error line for the refused file"
grep -q '^K=22\.1870' "$tmp/out" || fail "workbench: the model did not survive the refused load"
[ -e "$M" ] && fail "workbench: the marker file was created"
finish
