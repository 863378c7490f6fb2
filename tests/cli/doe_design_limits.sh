#!/bin/sh
# tests/cli/doe_design_limits.sh - a design file runs in the vehicle-file
# sandbox, under its limits, and its messages say "design file" (a design
# file that ran too long said "the vehicle file runs too long"); a vehicle
# file's say "vehicle file" as before.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch doe_design_limits
printf 'while true do end\n' > "$T/loop.lua"
printf 'local t = {}\nfor i = 1, 1e8 do t[i] = i end\nreturn t\n' > "$T/big.lua"
printf 'os.execute("true")\nreturn {}\n' > "$T/os.lua"
printf 'return setmetatable({}, { __gc = function() end })\n' > "$T/gc.lua"
# refused FILE MESSAGE: doe FILE fails with "doe: $T/FILE" and MESSAGE (an ERE)
refused() { expect_exit 1 "$KS" -v "$V" -e "doe $T/$1"
  expect_err_match "^kinestat: doe: $T/$(printf %s "$1" | sed 's/\./\\./g')$2"; }
refused loop.lua ': the design file runs too long \(more than 20 million instructions\): a design file is data, not a program$'
refused big.lua ': the design file uses too much memory \(more than 64 MiB\)$'
refused os.lua ":1: 'os' is not available in a design file \(design files are data: no os, io, require, load, loadfile, dofile or debug\)$"
refused gc.lua ":.*'__gc' is not available in a design file \(design files are data\)"
grep -q 'vehicle file' /tmp/ks_err.$$ && fail "a design file called a vehicle file: $(err)"
# the same files as vehicle files
expect_exit 1 "$KS" -v "$T/loop.lua"
expect_err_match "^kinestat: $T/loop\.lua: the vehicle file runs too long \(more than 20 million instructions\): a vehicle file is data, not a program$"
expect_exit 1 "$KS" -v "$T/os.lua"
expect_err_match "'os' is not available in a vehicle file \(vehicle files are data: "
# a sound design still runs after them (the limits are the file's)
printf 'return { factors = { { "front.N3.z", 650, 700, 25 } }, quantities = { "K_FL" } }\n' > "$T/ok.lua"
expect_exit 1 sh -c "printf 'doe %s\ndoe %s\n' \"\$1\" \"\$2\" | \"\$0\" \"\$3\"" "$KS" "$T/loop.lua" "$T/ok.lua" "$V"
expect_out_match '^variants asked +3$'
expect_out_match '^   variant front_N3_z_mm K_FL_N_per_mm$'
finish
