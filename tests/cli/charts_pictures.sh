# The guide's pictures of the overlay charts: scripts/guide-pictures.sh runs
# (its commands are valid) and draws each picture the charts chapter shows,
# a whole 800x500 PNG, into a scratch folder; the pictures committed are the
# ones it draws, and the chapter shows each; so is the report chapter's
# picture of a chart page.
. tests/lib.sh
need gnuplot pdfunite pdftotext pdftoppm pdfinfo
gnuplot -e 'set terminal' 2>&1 | grep -q pngcairo || { echo "skipped: this gnuplot has no pngcairo"; exit 77; }
scratch charts_pictures
expect_exit 0 env KS="$KS" sh scripts/guide-pictures.sh "$T/pictures"
drawn=$(cd "$T/pictures" && ls *.png | sort | tr '\n' ' ')
[ -n "$drawn" ] || fail "the script drew no picture"
kept=$(cd man/guide/pictures && ls *.png | sort | tr '\n' ' ')
[ "$drawn" = "$kept" ] || fail "the pictures drawn ($drawn) are not those committed ($kept)"
# every picture under man/guide/pictures is one the script draws (the
# report chapter's page among them: A4 landscape at 70 dpi, 818x579)
all_drawn=$(cd "$T/pictures" && find . -name '*.png' | sort | tr '\n' ' ')
all_kept=$(cd man/guide/pictures && find . -name '*.png' | sort | tr '\n' ' ')
[ "$all_drawn" = "$all_kept" ] || fail "the pictures drawn ($all_drawn) are not those committed ($all_kept)"
head -c 24 "$T/pictures/report/chart-page.png" | od -An -tx1 | tr -d ' \n' |
  grep -q '^89504e470d0a1a0a0000000d49484452000003320*243$' || fail "report/chart-page.png: not an 818x579 PNG"
cat man/guide/*.md | grep -q "](pictures/report/chart-page.png)" || fail "no guide chapter shows pictures/report/chart-page.png"
for f in $drawn; do
  # the PNG's signature, its IHDR's width and height, and its IEND at the end
  head -c 24 "$T/pictures/$f" | od -An -tx1 | tr -d ' \n' |
    grep -q '^89504e470d0a1a0a0000000d49484452000003200*1f4$' || fail "$f: not an 800x500 PNG: $(head -c 24 "$T/pictures/$f" | od -An -tx1)"
  tail -c 8 "$T/pictures/$f" | od -An -tx1 | tr -d ' \n' | grep -q '^49454e44ae426082$' || fail "$f: cut short"
  cat man/guide/*.md | grep -q "](pictures/$f)" || fail "no guide chapter shows pictures/$f"
done
finish
