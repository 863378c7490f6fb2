#!/bin/sh
# tests/cli/repl.sh - the workbench without a terminal: the same commands
# read line by line from a pipe with plain output, Lua for any other line,
# unfinished chunks continued, lines of any length, `run SCRIPT.lua ARGS`,
# kinestat.quit() and kinestat.run(), scripts with -s, Ctrl-C (SIGINT)
# stopping a running chunk, the exit status.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch repl; tmp=$T

# commands and Lua lines from a pipe; no prompts, no dashboard escapes
cat > "$tmp/in" <<'EOS'
corner 3.0
x = kinestat.show("result").roll_deg
print(string.format("roll=%.4f", x))
for i = 1, 3 do
  print("line", i)
end
set front.N3 1401.5 420 700
return kinestat.show("corners").corners.FL.K
undo
quit
print("never")
EOS
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^roll +3\.0526 +deg'
expect_out_match '^roll=3\.0526$'
expect_out_match '^line	3$'
expect_out_match '^22\.72'
grep -q 'never' /tmp/ks_out.$$ && fail "a line after quit ran"
grep -q 'kinestat>' /tmp/ks_out.$$ && fail "a prompt was printed without a terminal"
grep -q "$(printf '\033')" /tmp/ks_out.$$ && fail "terminal escapes without a terminal"
[ -e "$tmp/history" ] && fail "a history file was written without a terminal"
[ -e "$tmp/.kinestat_history" ] && fail "~/.kinestat_history was written without a terminal"

# a line is a line whatever its length: a comment past 4095 bytes stays a
# comment (its tail is not run as a line of its own), a long Lua line runs
# whole, and CRLF line ends are taken off
x=$(head -c 4092 /dev/zero | tr '\0' x)
y=$(head -c 100000 /dev/zero | tr '\0' y)
printf -- '-- %sspring front off\ns = "%s"\nprint("len", #s)\nprint("crlf")\r\ncorner 3.0\n' "$x" "$y" > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
grep -q 'changed' /tmp/ks_out.$$ && fail "the tail of a long line ran as a line: $(grep changed /tmp/ks_out.$$)"
expect_out_match '^len	100000$'
expect_out_match '^crlf$'
expect_out_match '^roll +3\.0526 +deg'

# kinestat.quit(): the session ends after the line that called it (the rest
# of the line still runs); in a study run by `run` as well; in -s the study
# goes on to its end and the status is 0; quit by -e ends the session there
printf 'kinestat.quit(); print("same line")\nprint("never")\n' > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^same line$'
grep -q 'never' /tmp/ks_out.$$ && fail "a line after kinestat.quit() ran"
[ -s /tmp/ks_err.$$ ] && fail "kinestat.quit() wrote to stderr: $(head -c 300 /tmp/ks_err.$$)"
printf 'kinestat.quit()\nprint("rest of the study")\n' > "$tmp/quit.lua"
printf 'run %s\nprint("never")\n' "$tmp/quit.lua" > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^rest of the study$'
grep -q 'never' /tmp/ks_out.$$ && fail "a line after a study's kinestat.quit() ran"
expect_exit 0 "$KS" -v "$V" -s "$tmp/quit.lua"
expect_out_match '^rest of the study$'
expect_exit 0 "$KS" -v "$V" -e quit -s "$tmp/quit.lua"
grep -q 'rest of the study' /tmp/ks_out.$$ && fail "-s ran after -e quit"
# kinestat.run from the workbench: a failing study's error comes back once
printf 'error("in a nested study")\n' > "$tmp/bad2.lua"
printf 'ok, e = pcall(kinestat.run, "%s"); print("caught", e)\n' "$tmp/bad2.lua" > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^caught	.*in a nested study$'
[ -s /tmp/ks_err.$$ ] && fail "a caught kinestat.run error was printed: $(head -c 300 /tmp/ks_err.$$)"

# --plain and --json in line mode
printf 'corner 3.0\n' | "$KS" --plain --json "$V" > "$tmp/json"
grep -Eq '^\{.*"roll_deg": ?3\.05' "$tmp/json" || fail "--json: no JSON line with roll_deg: $(head -c 200 "$tmp/json")"

# end of input ends the session with 0; a failed line makes the status 1
expect_exit 0 "$KS" "$V" < /dev/null
printf 'set front.N99 1 2 3\nprint("goes on")\n' > "$tmp/in"
expect_exit 1 "$KS" "$V" < "$tmp/in"
expect_err_match "unknown hardpoint 'N99'"
expect_out_match '^goes on$'
printf 'error("boom")\nprint("after")\n' > "$tmp/in"
expect_exit 1 "$KS" "$V" < "$tmp/in"
expect_err_match 'boom'
expect_out_match '^after$'
# an unfinished chunk at the end of input is not run, and says so (exit 1)
printf 'for i = 1, 2 do\n' > "$tmp/in"
expect_exit 1 "$KS" "$V" < "$tmp/in"
expect_err_match "stdin:1: 'end' expected near <eof> \(the input ended inside this Lua chunk: it did not run\)"

# run SCRIPT.lua ARGS from the workbench, on the live model
cat > "$tmp/study.lua" <<'EOS'
local ay = tonumber(arg[1])
kinestat.set("front.N3", {1401.5, 420, 700})
print(string.format("study %s %.4f", arg[2], kinestat.corner(ay).roll_deg))
EOS
printf 'run %s 3.0 tag\nshow result\n' "$tmp/study.lua" > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^study tag 3\.0151$'
expect_out_match '^roll +3\.0151'
printf 'error("in a study")\n' > "$tmp/bad.lua"
printf 'run %s\nprint("still here")\n' "$tmp/bad.lua" > "$tmp/in"
expect_exit 1 "$KS" "$V" < "$tmp/in"
expect_err_match 'in a study'
expect_out_match '^still here$'

# kinestat -s SCRIPT.lua ARGS: a study without the dashboard
expect_exit 0 "$KS" -v "$V" -s "$tmp/study.lua" 3 batch
expect_out_match '^study batch 3\.0151$'
expect_exit 1 "$KS" -v "$V" -s "$tmp/bad.lua"
expect_err_match 'in a study'

# Ctrl-C (SIGINT) stops a study run by -s: a traceback and exit status 1.
# Once the study has printed, it is in its endless loop, under the handler
# (installed before it started), whose hook the loop meets: one SIGINT
# then, whenever it comes, stops it
printf 'print("start"); io.stdout:flush()\nwhile true do end\n' > "$tmp/loop.lua"
: > "$tmp/sout"; : > "$tmp/serr"
"$KS" -v "$V" -s "$tmp/loop.lua" > "$tmp/sout" 2> "$tmp/serr" &
pid=$!
wait_for '^start$' "-s: the study's start" "$tmp/sout"
kill -s INT $pid
wait $pid; st=$?
[ $st = 1 ] || fail "-s after SIGINT: exit status $st, want 1"
grep -q 'interrupted!' "$tmp/serr" || fail "-s after SIGINT: no 'interrupted!' ($(cat "$tmp/serr"))"

# the configuration file: ~/.config/kinestat/init.lua runs at the start of a
# workbench session (not in batch mode); KINESTAT_INIT names another, empty: none
mkdir -p "$tmp/.config/kinestat"
printf 'greeting = 42\nkinestat.spring("RR", "off")\n' > "$tmp/.config/kinestat/init.lua"
printf 'print("greeting", greeting)\nreturn kinestat.corner(3).roll_deg\n' > "$tmp/in"
expect_exit 0 "$KS" "$V" < "$tmp/in"
expect_out_match '^greeting	42$'
expect_out_match '^5\.69'
expect_exit 0 "$KS" -v "$V" -e 'show vehicle' --json
grep -q '"RR":{[^}]*"on":false' /tmp/ks_out.$$ && fail "the init file ran in batch mode"
expect_exit 0 env KINESTAT_INIT= "$KS" "$V" < "$tmp/in"
expect_out_match '^greeting	nil$'
printf 'print("other init")\n' > "$tmp/other.lua"
expect_exit 0 env KINESTAT_INIT="$tmp/other.lua" "$KS" "$V" < /dev/null
expect_out_match '^other init$'
rm -rf "$tmp/.config"

# SIGINT stops a running chunk; the session goes on with the model intact.
# The chunk prints, then loops for ever: once its line shows, it runs (the
# print and the loop are one chunk), and one SIGINT stops it
mkfifo "$tmp/fifo"; : > "$tmp/out"; : > "$tmp/err"
"$KS" "$V" > "$tmp/out" 2> "$tmp/err" < "$tmp/fifo" &
pid=$!
exec 3> "$tmp/fifo"
printf 'set front.N3 1401.5 420 700\nprint("start"); io.stdout:flush(); while true do end\n' >&3
wait_for '^start$' "the workbench's chunk" "$tmp/out"
kill -s INT $pid
wait_for 'interrupted' "SIGINT stopping the loop" "$tmp/err"
printf 'print("K=" .. kinestat.show("corners").corners.FL.K)\nquit\n' >&3
exec 3>&-
wait $pid; st=$?
[ $st = 1 ] || fail "exit status $st after an interrupted chunk (want 1: a line failed)"
grep -q '^K=22\.72' "$tmp/out" || fail "the model did not survive the interrupt: $(cat "$tmp/out")"
finish
