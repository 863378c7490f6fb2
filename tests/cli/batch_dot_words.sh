#!/bin/sh
# tests/cli/batch_dot_words.sh - a command whose first word starts with a dot:
# a number (corner .5, analyze .5, corner .3e1) or a path (load ./v.lua,
# load ../v.lua) is that command, in -e and in the workbench's lines; it was
# taken as Lua field access ("unknown command 'corner'; did you mean
# 'corner'?").  Lua field access after a name (corner .x, corner . x,
# corner.x) still runs as Lua, and Lua's own error on a line that starts
# with a command's name says why the line is Lua.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch batch_dot_words

# corner .3e1 is corner 3: Table 6's cornering roll, 3.0526 deg
expect_exit 0 "$KS" -v "$V" -e 'corner .3e1'
expect_out_match '^roll +3\.0526 +deg$'
# corner .5 and analyze .5 are the same commands as with 0.5, to the digit
for c in corner analyze; do
  expect_exit 0 "$KS" -v "$V" -e "$c 0.5"; out > "$T/$c.0"
  expect_exit 0 "$KS" -v "$V" -e "$c .5"; out > "$T/$c.dot"
  cmp -s "$T/$c.0" "$T/$c.dot" || fail "$c .5 is not $c 0.5: $(head -c 300 "$T/$c.dot") $(err | head -c 200)"
  grep -Eq '^lateral acceleration AY +0\.5000 +m/s\^2$' "$T/$c.dot" || fail "$c .5: AY is not 0.5: $(head -c 200 "$T/$c.dot")"
done
# the same in the workbench's lines (a pipe)
printf 'corner .5\nanalyze .5\n' | "$KS" --plain "$V" > "$T/repl" 2> "$T/repl.err" || fail "corner .5 in the workbench: $(cat "$T/repl.err")"
[ "$(grep -Ec '^lateral acceleration AY +0\.5000 +m/s\^2$' "$T/repl")" = 2 ] ||
  fail "corner .5 and analyze .5 in the workbench: $(head -c 300 "$T/repl") $(cat "$T/repl.err")"
# a path that starts with ./ or ../
expect_exit 0 "$KS" -e "load ./$V" -e 'corner 3'
expect_out_match '^roll +3\.0526 +deg$'
mkdir "$T/sub" && cp "$V" "$T/v.lua"
(cd "$T/sub" && "$KSABS" -e 'load ../v.lua' -e 'corner 3') > "$T/up" 2>&1 || fail "load ../v.lua: $(cat "$T/up")"
grep -Eq '^roll +3\.0526 +deg$' "$T/up" || fail "load ../v.lua, corner 3: $(head -c 300 "$T/up")"
# Lua field access after a command's name stays Lua
expect_exit 0 "$KS" -v "$V" -e 'corner = { x = 7, y = { z = 8 } }' -e 'corner .x' -e 'corner . y . z' -e 'corner.x'
[ "$(out | tr '\n' ' ')" = "7 8 7 " ] || fail "Lua field access after a command's name: '$(out)' $(err)"
# an undefined field access is Lua's error, not an unknown command
expect_exit 1 "$KS" -v "$V" -e 'corner .x'
expect_err_match "attempt to index a nil value \(global 'corner'\)"
grep -q 'unknown command' /tmp/ks_err.$$ && fail "corner .x: $(err)"
# Lua that does not parse after a command's name: Lua's message and why it is Lua
expect_exit 1 "$KS" -v "$V" -e 'corner :5'
expect_err_match "<name> expected near '5' \(a line of 'corner' followed by"
grep -q 'unknown command' /tmp/ks_err.$$ && fail "corner :5: $(err)"
finish
