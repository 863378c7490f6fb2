#!/bin/sh
# tests/cli/man.sh - the man pages: every section of kinestat(1),
# kinestat-lua(7) and kinestat-vehicle(5) is there, the command list is the
# command table, and every example of kinestat(1)'s EXAMPLES section runs
# (jq's way: the manual's examples are tests).  That groff renders them
# without a warning and make install puts them in place:
# tests/cli/man_render.sh and tests/cli/man_pages.sh.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
tmp=$(mktemp -d /tmp/ks_man.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
export HOME="$tmp" KINESTAT_HISTORY="$tmp/history"
make --no-print-directory -s build/man/kinestat.1 >/dev/null 2>&1 || fail "make build/man/kinestat.1"
M=build/man/kinestat.1
for sec in NAME SYNOPSIS DESCRIPTION OPTIONS WORKBENCH COMMANDS 'LUA API' 'VEHICLE FILES' FILES ENVIRONMENT EXAMPLES 'EXIT STATUS'; do
  grep -q "^\.SH $sec\$" $M || fail "no section $sec"
done
for c in $("$KS" --help | sed -n 's/^  \([a-z]*\) .*/\1/p'); do
  grep -q "^\.B $c" $M || fail "command $c missing from the man page"
done
for w in KINESTAT_HISTORY '\.kinestat_history' inputrc '\\-\\-plain' Ctrl\\\\-C 'kinestat\\-lua (7)' 'kinestat\\-vehicle (5)'; do
  grep -q -- "$w" $M || fail "the man page does not mention $w"
done
# the Lua API's page (7) and the vehicle file's (5): their sections and words
make --no-print-directory -s build/man/kinestat-lua.7 build/man/kinestat-vehicle.5 >/dev/null 2>&1 ||
  fail "make build/man/kinestat-lua.7 build/man/kinestat-vehicle.5"
L=build/man/kinestat-lua.7 F=build/man/kinestat-vehicle.5
for sec in NAME SYNOPSIS DESCRIPTION FILES 'SEE ALSO'; do
  grep -q "^\.SH $sec\$" $L || fail "kinestat-lua(7) has no section $sec"
done
for sec in NAME SYNOPSIS DESCRIPTION SECURITY FILES 'SEE ALSO'; do
  grep -q "^\.SH $sec\$" $F || fail "kinestat-vehicle(5) has no section $sec"
done
for w in 'kinestat\.load' 'kinestat\.vehicle' 'v:copy' 'kinestat\.shard' 'kinestat\.commands'; do
  grep -q -- "$w" $L || fail "kinestat-lua(7) does not mention $w"
done
for w in double_wishbone multilink macpherson strut_box antiroll_bar tyre_rate bushing upper_ball_joint top_mount \
    link5_inner 'ISO 8855' 'import chrono' loadfile getmetatable '64 MiB'; do
  grep -q -- "$w" $F || fail "kinestat-vehicle(5) does not mention $w"
done
# the examples: lines of the EXAMPLES section that run kinestat, roff
# escapes undone; the workbench line runs without a terminal (line mode)
sed -n '/^\.SH EXAMPLES/,/^\.SH /p' man/kinestat.1.in |
  sed -n '/^\.nf/,/^\.fi/p' | grep -E '^(kinestat |(echo|printf) .*\| kinestat )' |
  sed -e 's/\\-/-/g' -e 's/\\e/\\/g' -e 's/\\(dq/"/g' -e "s/\\\\(aq/'/g" > "$tmp/examples"
n=0
while IFS= read -r line; do
  n=$((n + 1))
  cmd=$(printf '%s\n' "$line" | sed -e 's/^kinestat /"$KS" /' -e 's/| kinestat /| "$KS" /')
  sh -c "$cmd" > "$tmp/out.$n" 2> "$tmp/err.$n" < /dev/null ||
    fail "man example fails: $line ($(head -c 300 "$tmp/err.$n"))"
done < "$tmp/examples"
[ "$n" -ge 8 ] || fail "only $n examples found in the man page"
# what the workbench's examples print (cornering table: roll 3.053; N3 z = 700: 3.015)
grep -q 'kinestat vehicles/zhou2020.lua$' "$tmp/examples" || fail "the workbench example is missing"
cat "$tmp"/out.* > "$tmp/all"
grep -Eq '^roll +3\.0526 +deg' "$tmp/all" || fail "the pipe example does not print roll 3.0526"
grep -Eq '^3\.0151[0-9]*	3\.0525' "$tmp/all" || fail "the Lua example does not print 3.0151 and 3.0526"
grep -Eq '^ *K .* 22\.72' "$tmp/all" || fail "the saved model does not show K 22.72"
# the MacPherson's K 27.448 and the Chrono MacPherson front cornering as vehicles/macpherson.lua (2.7259 deg);
# the Chrono vehicle file, whose multi-link rear has its spring on the trailing link, at 3.8357 deg
# (tests/cli/import_chrono.sh holds that against the vehicle file with spring_on = "link")
grep -Eq '^  K  wheel rate, eq\. 25 \(N/mm\) +27\.4479 +27\.4479 ' "$tmp/all" || fail "the MacPherson example does not show K 27.4479"
grep -Eq '^roll +2\.7259 +deg' "$tmp/all" || fail "the Chrono import example does not corner at 2.7259 deg"
grep -q '"roll_deg":3\.8357' "$tmp/all" || fail "the Chrono vehicle file example does not corner at 3.8357 deg"
rm -f /tmp/mine.lua
finish
