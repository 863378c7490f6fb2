# report FILE.html in a browser: a headless chromium opens the page (with
# a baseline pinned, a point moved) and its screenshot is not blank: the
# title, the tables and the inline SVG charts give it ink all the way down
# (gnuplot reads the PNG back); skipped with a note where chromium is
# missing or cannot run (no sandbox it may use, no display libraries).
. tests/lib.sh
need gnuplot chromium
scratch report_browser
export KINESTAT_INIT=
expect_exit 0 "$KS" -v "$V" -e baseline -e 'set FL.N7 dy=2' -e "report $T/r.html"
[ -s "$T/r.html" ] || { fail "no report was written"; finish; exit 1; }
chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$T/chromium" --window-size=1000,6000 \
  --screenshot="$T/shot.png" "file://$T/r.html" > "$T/chromium.log" 2>&1
if [ ! -s "$T/shot.png" ]; then
  echo "skipped: chromium cannot run here: $(tail -c 300 "$T/chromium.log")"
  finish
  exit 77
fi
gnuplot -e "set table '$T/shot.txt'; plot '$T/shot.png' binary filetype=png with rgbimage" 2>/dev/null
# ink in each band of 1000 rows (the page is longer than the window)
awk 'NF >= 5 && $3 < 200 { n[int($2 / 1000)]++ } END { for (b = 0; b < 6; b++) print b, n[b] + 0 }' "$T/shot.txt" > "$T/ink"
while read -r band ink; do
  [ "$ink" -gt 5000 ] || fail "the screenshot's band $band (of 1000 rows) is blank: $ink dark pixels"
done < "$T/ink"
# colour: the charts' curves (blue, red ...) are drawn, not only text
awk 'NF >= 5 && ($5 - $3 > 80 || $3 - $5 > 80) { n++ } END { exit !(n > 500) }' "$T/shot.txt" || fail "no coloured curve in the screenshot"
finish
