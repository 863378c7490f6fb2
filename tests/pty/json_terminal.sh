#!/bin/sh
# tests/pty/json_terminal.sh - --json with a terminal on standard input and
# standard output to a file: the prompt, the echo, print's text, the Ctrl-C
# note and the quit question go to the terminal (standard error), so that every line of
# standard output is one JSON value (the prompt went to standard output,
# into the JSON lines).  Every wait polls in a bounded loop.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
printf 'exec "$@" > "%s/out.jsonl"\n' "$tmp" > "$tmp/redir.sh"
wrap="sh $tmp/redir.sh" args=--json
start j
wait_for 'kinestat> *$' "the prompt on the terminal"
keys 'corner 3' Enter
wait_file "$tmp/out.jsonl"
keys 'print("x" .. "y")' Enter
wait_for '^xy *$' "print's text on the terminal (standard error)"
keys C-c
wait_for '\^C \(quit or Ctrl-D leaves\)' "the Ctrl-C note on the terminal"
keys 'set FL.N3 dz=1' Enter
keys 'quit' Enter
wait_for 'kinestat: the model differs from .*: leave without saving\? \(y/n\)' "the quit question on the terminal"
keys 'y' Enter
ended j 0
grep -q 'kinestat>' "$tmp/out.jsonl" && fail "the prompt went to standard output: $(head -c 300 "$tmp/out.jsonl")"
F=$tmp/out.jsonl "$KS" -s /dev/stdin <<'LUA' || fail "standard output is not JSON lines: $(head -c 400 "$tmp/out.jsonl")"
local json = dofile("tests/json.lua")
local v = {}
for line in io.lines(os.getenv("F")) do v[#v + 1] = json.decode(line) end
assert(#v == 3, "lines: " .. #v)
assert(math.abs(v[1].roll_deg - 3.0526) < 5e-5, "corner 3's roll: " .. tostring(v[1].roll_deg))
assert(type(v[2]) == "table" and v[2].changed == "set FL.N3 dz=1 (to 1401.5 420 673)", "set's record")
assert(type(v[3]) == "table" and v[3].quit == true, "quit's record")
LUA
finish
