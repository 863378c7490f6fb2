#!/bin/sh
# Strut boxes in vehicle files (paper Table 5): refused boxes name the joint
# (and its line in the file), the axle and the axis; an
# axle without a box gets a clear message; a box that excludes the current
# mounts still works.
. tests/lib.sh
# the lines of the front and rear constructors (and of N4) in the paper's vehicle
FL=$(grep -n 'front = double_wishbone' "$V" | cut -d: -f1); RL=$(grep -n 'rear = multilink' "$V" | cut -d: -f1)
N4=$(grep -n 'N4 = {1330' "$V" | cut -d: -f1)
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
# variant NAME SED-EXPRESSION: the paper's vehicle with one edit
variant() { sed -e "$2" "$V" > "$T/$1.lua"; cmp -s "$V" "$T/$1.lua" && fail "variant $1: the edit did not apply"; }

# refused NAME SED-EXPRESSION AXLE FIELD REGEX: the variant's load fails with
# "NAME.lua:LINE: REGEX", LINE the variant's first line that matches FIELD
refused() { variant "$1" "$2"; expect_exit 1 $KS -v "$T/$1.lua" -e "opt strut $3"
  expect_err_match "$1\.lua:$(line_of "$T/$1.lua" "$4"): $5"; }
refused minmax 's/N1 = {{1190, 1490}/N1 = {{1590, 1490}/' front \
  "N1 = [{][{]" "front: strut_box\.N1: axis x: min 1590 > max 1490"
refused nan 's/N3 = {{-1642, -1342}, {315, 615}/N3 = {{-1642, -1342}, {315, 0\/0}/' rear \
  "N3 = [{][{]-1642" "rear: strut_box\.N3: axis y: min and max must be finite numbers"
refused noaxis 's/N3 = {{1251.5, 1551.5}, {270, 570}, {522, 822}}/N3 = {{1251.5, 1551.5}, {270, 570}}/' front \
  "N3 = [{][{]1251" "front corner FL: strut_box\.N3: axis z is missing"
# N1 z [205, 355] and N3 z [300, 822] meet, and x and y meet already: N1 = N3 is possible
refused coincide 's/N3 = {{1251.5, 1551.5}, {270, 570}, {522, 822}}/N3 = {{1251.5, 1551.5}, {270, 570}, {300, 822}}/' front \
  "strut_box =" "front: strut_box: the boxes of N1 and N3 overlap on every axis \(x \[1190, 1490\] and \[1251\.5, 1551\.5\], y \[500, 800\] and \[270, 570\], z \[205, 355\] and \[300, 822\]\): N1 and N3 could coincide"

# a refused file leaves the live model as it was
expect_exit 1 $KS -v $V -e "load $T/coincide.lua"
expect_err_match 'front: strut_box: the boxes of N1 and N3 overlap'
cat > "$T/keep.lua" <<LUA
assert(not pcall(kinestat.load, "$T/coincide.lua"))
assert(not pcall(kinestat.load, "$T/minmax.lua"))
assert(kinestat.opt("strut", "front").K_after > 29.19)
print("ok")
LUA
expect_exit 0 $KS -v $V -s "$T/keep.lua"
expect_out_match '^ok$'

# an axle without a strut_box
awk '/strut_box = {  *-- Table 5/ { skip = 4 } skip > 0 { skip--; next } { print }' "$V" > "$T/nobox.lua"
grep -q 'strut_box' "$T/nobox.lua" || fail "nobox: the rear box should remain"
expect_exit 0 $KS -v "$T/nobox.lua" -e 'opt strut rear'
expect_exit 1 $KS -v "$T/nobox.lua" -e 'opt strut front'
expect_err_match 'front: the vehicle file gives no strut_box for this axle'
expect_exit 1 $KS -v "$T/nobox.lua" -e 'opt strut both objective=roll 3 apply'
expect_err_match 'front: the vehicle file gives no strut_box'

# a box that excludes the current mounts (front N1 x from 1400, N3 z from 700): still works
variant exclude 's/N1 = {{1190, 1490}/N1 = {{1400, 1490}/; s/{270, 570}, {522, 822}}/{270, 570}, {700, 822}}/'
expect_exit 0 $KS --json -v "$T/exclude.lua" -e 'opt strut front apply' -e 'show hardpoints'
expect_out_match '"K_before":22\.18[0-9]*,"K_after":29\.19[0-9]*'
expect_out_match '"N1_before":\[1340,650,205\],"N3_before":\[1401\.5,420,672\],"N1":\[1490,625\.3[0-9]*,205\]'
# a smaller box, with an optimum below the paper's: x of N1 at most 1300, N3 z at most 700
variant small 's/N1 = {{1190, 1490}/N1 = {{1190, 1300}/; s/{270, 570}, {522, 822}}/{270, 570}, {522, 700}}/'
expect_exit 0 $KS --json -v "$T/small.lua" -e 'opt strut front'
out | grep -o '"N1":\[[^]]*\],"N3":\[[^]]*\]' > "$T/small.pts"
awk -F'[][,]' '{ if ($2 > 1300 || $2 < 1190 || $9 > 700 || $9 < 522) exit 1 }' "$T/small.pts" ||
  fail "small box: optimum outside the box: $(cat "$T/small.pts")"
finish
