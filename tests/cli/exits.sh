# Every way out of main: its exit status and its message (0 for the help
# and version, 2 for bad options, 1 for a vehicle that does not load or a
# line that failed).  Under the sanitizer pass (make asan) the same runs
# also show that none of them leaks or touches freed memory.
. tests/lib.sh
scratch exits
export KINESTAT_INIT=
# exits STATUS REGEX ARGS...: kinestat ARGS exits STATUS, printing a line /REGEX/ (stdout or stderr)
exits() {
  want=$1; re=$2; shift 2
  expect_exit "$want" "$KS" "$@"
  cat /tmp/ks_out.$$ /tmp/ks_err.$$ | grep -Eq -- "$re" || fail "kinestat $*: no line /$re/: $(head -c 300 /tmp/ks_err.$$)"
}
exits 0 '^usage: kinestat ' --help
exits 0 '^usage: kinestat ' -h
exits 0 '^kinestat [0-9]+\.[0-9]+' --version
exits 0 '^\.B analyze' --help-roff
exits 2 "^kinestat: unknown option '-v' or missing argument" -v
exits 2 "^kinestat: unknown option '--no-such-option'" --no-such-option
exits 2 "^kinestat: one vehicle at a time" "$V" "$V"
exits 1 '^kinestat: no/such/vehicle\.lua: cannot open the vehicle file' no/such/vehicle.lua
exits 1 '^kinestat: no/such/vehicle\.lua: cannot open the vehicle file' -v no/such/vehicle.lua -e help
exits 0 '^commands' "$V" -e help
# -e quit ends the session before the study
exits 0 '^quit +yes' -e quit -s tests/lua/api.lua
grep -q 'api: all checks passed' /tmp/ks_out.$$ && fail "-s ran after -e quit"
# line mode: a long line, a Lua error, quit from Lua, the end of input
x=$(head -c 20000 /dev/zero | tr '\0' x)
printf -- '-- %s\nerror("boom")\ncorner 3\nkinestat.quit()\nprint("never")\n' "$x" > "$T/in"
expect_exit 1 "$KS" "$V" < "$T/in"
expect_err_match 'boom'
expect_out_match '^roll +3\.0526 +deg'
grep -q never /tmp/ks_out.$$ && fail "a line after kinestat.quit() ran"
finish
