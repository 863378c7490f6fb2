# report FILE.html: one page with nothing outside it (no script, no link,
# no src, no address but its own anchors), a figure of inline SVG for each
# chart the record lists (gnuplot's svg, the baseline's curves dashed; the
# four wheel loads against AY and against AX among them), an
# HTML table for each table, holding every line of geometry and compare 3
# as those commands print them (a browser draws it: report_browser.sh).
. tests/lib.sh
need gnuplot
scratch report_html
export KINESTAT_INIT=
norm() { sed 's/[[:space:]]\{1,\}/ /g; s/^ //; s/ $//' "$@"; }
for c in geometry "compare 3"; do
  expect_exit 0 "$KS" -v "$V" -e baseline -e 'set FL.N7 dy=2' -e "$c"
  out | sed -n '/^changed /,$p' | sed 1d | norm > "$T/$(echo "$c" | tr ' ' _).txt"
done
expect_exit 0 "$KS" -v "$V" --json -e baseline -e 'set FL.N7 dy=2' -e "report $T/r.html"
tail -1 /tmp/ks_out.$$ > "$T/rec.json"
h="$T/r.html"
head -c 41 "$h" | grep -q '^<!DOCTYPE html>' || fail "not an HTML page: $(head -c 60 "$h")"
grep -q '</html>' "$h" || fail "the page has no end"
grep -Eiq '<script|<link|<img|<iframe|src=|@import|url\(|href="[^#]|href=.http' "$h" && fail "the page refers to something outside it: $(grep -Eio '<script|<link|<img|<iframe|src=[^ ]*|@import|url\([^)]*|href="[^#][^"]*' "$h" | head -3)"
# the record's sections: charts and tables
ks_lua "$T/rec.json" "$h" > "$T/counts" <<'LUA' || fail "the record: $(cat "$T/counts")"
local r = dofile("tests/rows.lua").lines(arg[1])[1]
assert(r.output:match("r%.html$") and r.format == "html", "output " .. tostring(r.output))
print(#r.sections, #r.left_out)
LUA
set -- $(cat "$T/counts")
[ "$1" = 22 ] || fail "$1 sections, not 22"
[ "$(grep -c '^<svg' "$h")" = 15 ] || fail "$(grep -c "^<svg" "$h") inline SVG charts, not 15"
[ "$(grep -c "^<figure>" "$h")" = 15 ] || fail "not 15 figures"
[ "$(grep -c '<table class="rec">' "$h")" = $((1 + 22 - 15 - $2)) ] || fail "$(grep -c '<table class="rec">' "$h") tables"
grep -q 'stroke-dasharray' "$h" || fail "no dashed (baseline) curve in the SVG"
grep -q 'camber, baseline' "$h" || fail "no 'camber, baseline' in the charts' keys"
grep -q '<h2>22&nbsp; What changed since the baseline</h2>' "$h" || fail "no section of what changed"
# the wheel loads' two charts, each with the baseline's curves
grep -q '<h2>19&nbsp; The four wheel loads against AY</h2>' "$h" || fail "no chart of the wheel loads against AY"
grep -q '<h2>21&nbsp; The four wheel loads against AX</h2>' "$h" || fail "no chart of the wheel loads against AX"
[ "$(grep -c 'wheel load FL, baseline' "$h")" = 2 ] || fail "$(grep -c 'wheel load FL, baseline' "$h") wheel-load charts with the baseline's curves, not 2"
grep -q '<text>in the equilibrium against longitudinal acceleration' "$h" || fail "no wheel-load chart's own title against AX"
# the tables' lines as the commands print them
sed -n 's/^<tr><td[^>]*>\(.*\)<\/td><td>\(.*\)<\/td><\/tr>$/\1  \2/p' "$h" |
  sed 's/&lt;/</g; s/&gt;/>/g; s/&quot;/"/g; s/&amp;/\&/g' | norm > "$T/rows.txt"
for f in geometry compare_3; do
  [ -s "$T/$f.txt" ] || fail "$f: no table from the command"
  miss=$(while IFS= read -r l; do [ -z "$l" ] || grep -qxF -- "$l" "$T/rows.txt" || echo "$l"; done < "$T/$f.txt" | head -3)
  [ -z "$miss" ] || fail "$f: lines not in the page's tables: $miss"
done
grep -qx 'roll gradient (linear, design position) 9.9523 9.9522 -0.0001 deg/g' "$T/rows.txt" || fail "compare's roll gradient not in the page"
finish
