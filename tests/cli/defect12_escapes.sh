#!/bin/sh
# tests/cli/defect12_escapes.sh - a name or an error message cannot drive
# the terminal: control characters (ESC, BEL, a newline in a name) reach
# standard output and standard error as \ddd escapes, the dashboard shows
# them as '?', a chart's text drawn in the terminal holds none, and the JSON
# has them as \u escapes.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need gnuplot
scratch defect12
ESC=$(printf '\033'); BEL=$(printf '\007')
sed -e 's/^  name = "[^"]*"/  name = "\\27[2J\\27]0;owned\\7 car\\nK 99"/' "$V" > "$T/name.lua"
expect_exit 0 "$KS" -v "$T/name.lua" -e 'show vehicle' -e 'analyze 3'
grep -q "$ESC\|$BEL" /tmp/ks_out.$$ && fail "show vehicle printed a control character"
expect_out_match '^vehicle +\\027\[2J\\027\]0;owned\\007 car\\010K 99$'
expect_exit 0 "$KS" -v "$T/name.lua" --json -e 'show vehicle'
expect_out_match '"name":"\\u001b\[2J\\u001b\]0;owned\\u0007 car\\nK 99"'
# an error message through stderr
{ printf '%s\n' 'error("\27]0;title\7 x")'; cat "$V"; } > "$T/err.lua"
expect_exit 1 "$KS" -v "$T/err.lua" -e 'show vehicle'
grep -q "$ESC\|$BEL" /tmp/ks_err.$$ && fail "the error message holds a control character"
expect_err_match "^kinestat: $T/err.lua:1: \\\\027\]0;title\\\\007 x$"
# a Lua line's error, with C1 controls (U+009B, CSI in some terminals) too
expect_exit 1 "$KS" -v "$V" -e 'error("a\27[31m\194\155b")'
expect_err_match '^kinestat: stdin:1: a\\027\[31m\\194\\155b$'
# the chart drawn in the terminal (gnuplot's dumb text) with the name in its title
if true; then  # (gnuplot: need above)
  expect_exit 0 env COLUMNS=400 LINES=40 "$KS" -v "$T/name.lua" -e 'plot geometry to terminal'
  grep -q "$ESC\|$BEL" /tmp/ks_out.$$ && fail "the terminal chart holds a control character"
  expect_out_match '\[2J\]0;owned carK 99: the linkage'
fi
finish
