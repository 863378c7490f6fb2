#!/bin/sh
# tests/cli/defect24_terminal_size.sh - a chart in the terminal is at most
# 1024x1024 characters (beyond that gnuplot's dumb terminal draws 80x24
# without a word): a bigger size is refused, and the size the record reports
# is the size of the text drawn.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect24
need gnuplot
expect_exit 1 "$KS" -v "$V" -e 'corner 3' -e 'plot roll to terminal size 3000x3000'
expect_err_match '^kinestat: plot: size 3000x3000: a chart in the terminal is at most 1024x1024 characters$'
out | grep -q 'written to' && fail "says 'written to'"
# the largest: reported as drawn (the chart's rows and its widest row)
expect_exit 0 "$KS" -v "$V" --json -e 'corner 3' -e 'plot roll to terminal size 1024x300'
tail -n 1 /tmp/ks_out.$$ > "$T/json"
printf '%s\n' 'local j = dofile("tests/json.lua").decode(io.open(arg[1]):read("a"))' \
  'local rows, widest = 0, 0' \
  'for l in (j.text .. "\n"):gmatch("(.-)\n") do if l ~= "" or rows > 0 then rows = rows + 1; widest = math.max(widest, #l) end end' \
  'print(j.size[1], j.size[2], widest, rows)' > "$T/size.lua"
"$KS" -s "$T/size.lua" "$T/json" > "$T/size" 2>&1
read w h widest rows < "$T/size"
[ "$w $h" = "1024 300" ] || fail "the record says $w x $h"
[ "$widest" = 1024 ] && [ "$rows" -ge 299 ] || fail "the text drawn is $widest x $rows, the record says $w x $h ($(cat "$T/size"))"
finish
