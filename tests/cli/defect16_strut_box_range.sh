#!/bin/sh
# tests/cli/defect16_strut_box_range.sh - strut_box bounds are range-checked
# like coordinates (at most 1e6 mm from O, finite, min <= max): a box of
# +-1e300 gave "K after 0, gain -100 %"; now the file is refused at load,
# naming the file, the line of the box's joint, the axle, the joint and the
# axis, with exit status 1 and no result of opt.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect16
try() { # try NAME SED-EXPRESSION MESSAGE-REGEX
  sed -e "$2" "$V" > "$T/$1.lua"
  cmp -s "$V" "$T/$1.lua" && fail "$1: the edit did not apply"
  expect_exit 1 "$KS" -v "$T/$1.lua" -e 'opt strut front'
  expect_err_match "^kinestat: $T/$1.lua:$(line_of "$T/$1.lua" "${3%%:*} = [{][{]"): front( corner FL)?: strut_box\.$3$"
  out | grep -q 'K after' && fail "$1: opt ran: $(out | grep 'K after')"
}
try huge 's/N1 = {{1190, 1490}/N1 = {{-1e300, 1e300}/' 'N1: axis x: \[-1e\+300, 1e\+300\] mm is out of range \(at most 1e\+06 mm from O\)'
try beyond 's/N3 = {{1251.5, 1551.5}, {270, 570}/N3 = {{1251.5, 1551.5}, {270, 1000001}/' 'N3: axis y: \[270, 1e\+06\] mm is out of range \(at most 1e\+06 mm from O\)'
try inf 's/{205, 355}}/{205, math.huge}}/' 'N1: axis z: min and max must be finite numbers'
try nan 's/{205, 355}}/{0\/0, 355}}/' 'N1: axis z: min and max must be finite numbers'
try reversed 's/N1 = {{1190, 1490}/N1 = {{1490, 1190}/' 'N1: axis x: min 1490 > max 1190'
# the limit itself is a box
sed -e 's/N1 = {{1190, 1490}/N1 = {{-1e6, 1e6}/' "$V" > "$T/edge.lua"
expect_exit 0 "$KS" -v "$T/edge.lua" -e 'show vehicle'
# and the paper's boxes give Table 6's optimum
expect_exit 0 "$KS" -v "$V" -e 'opt strut front'
expect_out_match '^K after \(eq\. 36\) +29\.1917 +N/mm$'
finish
