#!/bin/sh
# tests/cli/defect08_error_objects.sh - an error object with __tostring is
# shown by it (as lua.c does); error(), error(nil) and error({}) in a
# vehicle file say what they are, with the file and line (not "too much
# memory"); hand-made corner tables (not made by double_wishbone{} or
# multilink{}) are refused by name, so that no internal error shows and no
# message takes a location the file forged.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect08
# Lua lines and studies
expect_exit 1 "$KS" -v "$V" -e 'error(setmetatable({}, {__tostring = function() return "my error object" end}))'
expect_err_match '^kinestat: my error object$'
printf 'error(setmetatable({}, {__tostring = function() return "study object" end}))\n' > "$T/study.lua"
expect_exit 1 "$KS" -v "$V" -s "$T/study.lua"
expect_err_match '^kinestat: study object$'
expect_exit 1 "$KS" -v "$V" -e 'error({})'
expect_err_match '^kinestat: \(error object is a table value\)'
# vehicle files
n=0
for e in 'error()' 'error(nil)' 'error({})'; do
  n=$((n + 1))
  { echo "$e"; cat "$V"; } > "$T/err$n.lua"
  expect_exit 1 "$KS" -v "$T/err$n.lua" -e 'show vehicle'
  expect_err_match "^kinestat: $T/err$n.lua:1: an error without a message \(the error object is a (nil|table) value\)$"
  err | grep -q 'memory' && fail "$e reported as memory"
done
# a hand-made corner: a table of its own, or a constructor replaced by one
# that makes such tables, with a where of its own
{ sed -e 's/^return vehicle {/VEH = {/' "$V"; echo 'VEH.front = {raw = {}, kind = "foo"}'; echo 'return vehicle(VEH)'; } > "$T/raw.lua"
expect_exit 1 "$KS" -v "$T/raw.lua" -e 'show vehicle'
expect_err_match "^kinestat: $T/raw.lua(:[0-9]+)?: vehicle: front must be a suspension \(double_wishbone\{\.\.\.\}, macpherson\{\.\.\.\}, multilink\{\.\.\.\}, semi_trailing_arm\{\.\.\.\}, three_link\{\.\.\.\} or trailing_arm\{\.\.\.\}\)$"
for w in '{}' '"evil.lua:99: injected"'; do
  { echo "double_wishbone = function(t) return {kind = 'double_wishbone', raw = t, where = $w} end"
    sed -e 's/ N52 = {1509, 420, 678},//' "$V"; } > "$T/where.lua"
  expect_exit 1 "$KS" -v "$T/where.lua" -e 'show vehicle'
  expect_err_match "^kinestat: $T/where.lua:$(line_of "$T/where.lua" '^  front = double_wishbone'): vehicle: front must be a suspension"
  err | grep -q 'injected\|lua/vehicle.lua\|attempt to' && fail "where = $w: $(err)"
done
finish
