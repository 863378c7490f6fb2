# report FILE.pdf: its chart pages read as a printed K&C report's.  Each
# chart page (A4 landscape, 841 x 595 pt) rendered by pdftoppm is not
# blank (500 dark pixels or more at 30 dpi), and pdftotext -bbox finds on it:
# - the chart's title at 12 pt or more and every tic label at 10 pt or more
#   (pdftotext's box of a word of gnuplot's Sans, DejaVu Sans, is 0.775 of
#   its size: 9.3 pt and 7.75 pt high; they were 9 pt, 6.98 high);
# - every word at least 18 pt (a quarter inch) inside the paper's edge,
#   where a printer prints (the title was 7.7 pt from the top);
# - no "right axis": each axis titled by its curves.
. tests/lib.sh
need gnuplot pdfunite pdftotext pdftoppm
scratch report_chart_pages
export KINESTAT_INIT=
expect_exit 0 "$KS" -v "$V" -e "report $T/r.pdf"
pdftotext -bbox "$T/r.pdf" "$T/bbox.html" || fail "pdftotext -bbox"
# per landscape page: its number, the height of its shortest title word and
# of its shortest tic label (a number alone), and how near the edge a word comes
awk -F'"' '/<page / { w = $2; h = $4; n++; if (w > h) { land[n] = 1; W[n] = w; H[n] = h } }
  /<word / && (n in land) {
    x0 = $2; y0 = $4; x1 = $6; y1 = $8; t = $0; sub(/.*">/, "", t); sub(/<.*/, "", t); ht = y1 - y0
    if (!(n in near) || x0 < near[n]) near[n] = x0
    if (W[n] - x1 < near[n]) near[n] = W[n] - x1
    if (y0 < near[n]) near[n] = y0
    if (H[n] - y1 < near[n]) near[n] = H[n] - y1
    if (y0 < top[n] || !(n in top)) top[n] = y0
    # (a tic label: a number of two characters or more, wider than high;
    # one turned on its side, in an axis title, is higher than wide)
    if (t ~ /^-?[0-9]+(\.[0-9]+)?$/ && length(t) >= 2 && x1 - x0 > ht) { if (!(n in tic) || ht < tic[n]) tic[n] = ht }
    if (t == "Zhou," && (!(n in title) || ht < title[n])) title[n] = ht
  }
  END { for (p in land) printf "%d %.2f %.2f %.2f\n", p, (p in title) ? title[p] : 0, (p in tic) ? tic[p] : 0, near[p] }' \
  "$T/bbox.html" | sort -n > "$T/pages"
[ "$(wc -l < "$T/pages")" -ge 12 ] || fail "only $(wc -l < "$T/pages") chart pages: $(cat "$T/pages")"
while read -r p title tic near; do
  awk -v t="$title" 'BEGIN { exit !(t >= 9.3) }' || fail "page $p: the title's words are $title pt high (12 pt: 9.3)"
  awk -v t="$tic" 'BEGIN { exit !(t >= 7.75) }' || fail "page $p: a tic label is $tic pt high (10 pt: 7.75)"
  awk -v t="$near" 'BEGIN { exit !(t >= 18) }' || fail "page $p: a word $near pt from the paper's edge"
  # rendered in grey: the dark pixels of its lines and words (a blank page has none)
  pdftoppm -gray -r 30 -f "$p" -l "$p" -singlefile "$T/r.pdf" "$T/p" || fail "pdftoppm page $p"
  d=$(tail -c +16 "$T/p.pgm" | od -An -tu1 -v | tr -s ' ' '\n' | awk '$1 != "" && $1 < 128 { n++ } END { print n + 0 }')
  [ "$d" -gt 500 ] || fail "page $p is blank ($d dark pixels)"
done < "$T/pages"
pdftotext "$T/r.pdf" - | grep -qi 'right axis' && fail "'right axis' on a page: $(pdftotext "$T/r.pdf" - | grep -i 'right axis' | head -3)"
finish
