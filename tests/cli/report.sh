# report FILE.pdf: with a baseline pinned and a tie-rod point moved, the
# PDF has the record's pages, A4 (paper=letter: Letter), each rendered by
# pdftoppm not blank; pdftotext finds its titles (the report's, each
# section's (the four wheel loads against AY and against AX among them),
# the charts' own with "camber, baseline" in their key) and
# every line of the tables of show hardpoints, geometry, analyze 3,
# forces (at corner 3) and compare 3 as those commands print them, the roll
# gradient 9.9523 deg/g of the paper's vehicle (SPEC) among them; the live
# model and the last cornering result are as they were.
. tests/lib.sh
need gnuplot pdfunite pdftotext pdftoppm pdfinfo
scratch report
export KINESTAT_INIT=
# the commands' own tables, on the model as the report sees it
for c in "show hardpoints" geometry "analyze 3" "compare 3"; do
  expect_exit 0 "$KS" -v "$V" -e baseline -e 'set FL.N7 dy=2' -e "$c"
  out | sed -n '/^changed /,$p' | sed 1d > "$T/$(echo "$c" | tr ' ' _).txt"
done
expect_exit 0 "$KS" -v "$V" -e baseline -e 'set FL.N7 dy=2' -e 'corner 3' -e forces
# forces' table: what follows corner's record (each starts with the AY)
out | awk '/^lateral acceleration AY/ { n++ } n >= 2' > "$T/forces.txt"
norm() { sed 's/[[:space:]]\{1,\}/ /g; s/^ //; s/ $//' "$@"; }

expect_exit 0 "$KS" -v "$V" -e baseline -e 'set FL.N7 dy=2' -e 'corner 5' -e "report $T/r.pdf" \
  -e 'show hardpoints' -e 'show result'
out > "$T/run.txt"
pages=$(sed -n 's/^pages  *\([0-9][0-9]*\)$/\1/p' "$T/run.txt")
[ -n "$pages" ] || fail "the record gives no pages: $(head -c 300 "$T/run.txt")"
[ "$(pdfinfo "$T/r.pdf" | sed -n 's/^Pages: *//p')" = "$pages" ] || fail "pdfinfo: $(pdfinfo "$T/r.pdf" | grep Pages), the record $pages"
[ "${pages:-0}" -ge 20 ] || fail "only $pages pages"
pdfinfo -f 1 -l 1 "$T/r.pdf" | grep -q -E 'Page +1 size: +595.28 x 841.89 pts \(A4\)' || fail "page 1 is not A4: $(pdfinfo -f 1 -l 1 "$T/r.pdf" | grep size)"
pdfinfo -f 1 -l "$pages" "$T/r.pdf" | grep -q -E 'size: +841 x 595 pts' || fail "no landscape A4 chart page: $(pdfinfo -f 1 -l "$pages" "$T/r.pdf" | grep size | sort -u)"
# every page drawn: pdftoppm's PNG has dark pixels (gnuplot reads the PNG back)
dark() { gnuplot -e "set table '$1.txt'; plot '$1' binary filetype=png with rgbimage" 2>/dev/null
  awk 'NF >= 5 && $3 < 200 { n++ } END { print n + 0 }' "$1.txt"; }
pdftoppm -r 30 -png "$T/r.pdf" "$T/page"
n=0
for p in "$T"/page-*.png; do
  n=$((n + 1))
  [ "$(head -c 4 "$p" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "$p is not a PNG"
  d=$(dark "$p")
  [ "$d" -gt 20 ] || fail "page $n is blank ($d dark pixels)"
done
[ "$n" = "$pages" ] || fail "pdftoppm drew $n pages of $pages"
# the titles
pdftotext -layout "$T/r.pdf" "$T/all.txt"
pdftotext -f 1 -l 1 "$T/r.pdf" - | grep -q '^Zhou, Kim & Choi 2020, Tables 1-3: K&C report$' || fail "page 1's title"
for t in '1 The vehicle' '2 Hardpoints' '3 Wheel geometry at rest' 'Linear kinestatics and the roll-stiffness split' \
    "The links' and struts' forces at the cornering equilibrium" 'What changed since the baseline' \
    'wheel travel of the front axle, bump' 'wheel travel of the rear axle, roll' 'steering of the front axle against' \
    'roll and pitch against lateral acceleration' 'roll stiffness and lateral load' 'pitch and heave against longitudinal' \
    'forces in the links (tension > 0)' 'cornering equilibrium against lateral' \
    'equilibrium against longitudinal' 'strut force FL' 'camber, baseline' 'kingpin inclination, baseline' 'Ackermann, baseline' 'load transfer front, baseline' 'kinestat report: Zhou, Kim & Choi 2020' \
    '19 The four wheel loads against AY' '21 The four wheel loads against AX' \
    'the four wheel loads (static + change) in the cornering' \
    'the four wheel loads (static + change) in the equilibrium against' \
    'wheel load, static + change (N)' 'wheel load RR, baseline'; do
  grep -qF -- "$t" "$T/all.txt" || fail "no '$t' in the PDF's text"
done
grep -q 'Compliance' "$T/all.txt" && grep -q 'not in this report: compliance failed: compliance: front corner FL: bushing N4-N51' "$T/all.txt" \
  || fail "the compliance page does not say why it is left out"
# the tables: every line as the command prints it
norm "$T/all.txt" > "$T/all.norm"
for f in show_hardpoints geometry analyze_3 compare_3 forces; do
  [ -s "$T/$f.txt" ] || fail "$f: no table from the command"
  miss=$(norm "$T/$f.txt" | while IFS= read -r l; do [ -z "$l" ] || grep -qxF -- "$l" "$T/all.norm" || echo "$l"; done | head -3)
  [ -z "$miss" ] || fail "$f: lines not in the PDF: $miss"
done
grep -qx 'gradient, roll per g 9.9522 deg/g' "$T/all.norm" || fail "analyze's roll gradient 9.9522 deg/g (moved tie rod) not in the PDF"
grep -qx 'roll gradient (linear, design position) 9.9523 9.9522 -0.0001 deg/g' "$T/all.norm" || fail "compare's roll gradient 9.9523 -> 9.9522 not in the PDF"
grep -qx 'FL.N7 0.0000 2.0000 0.0000 mm' "$T/all.norm" || fail "the hardpoint moved is not on the page of what changed"
# the live model and the last result as they were
grep -Eq '^    N7 +1185\.0000 +372\.0000 +332\.0000 +mm' "$T/run.txt" || fail "FL.N7 is not where set put it: $(grep ' N7 ' "$T/run.txt" | head -1)"
grep -Eq '^lateral acceleration AY +5\.0000 +m/s\^2' "$T/run.txt" || fail "show result is not corner 5's: $(grep 'lateral acc' "$T/run.txt" | tail -1)"
# Letter
expect_exit 0 "$KS" -v "$V" -e "report $T/l.pdf paper=letter"
pdfinfo -f 1 -l 1 "$T/l.pdf" | grep -q -E 'Page +1 size: +612 x 792 pts \(letter\)' || fail "paper=letter: $(pdfinfo -f 1 -l 1 "$T/l.pdf" | grep size)"
pdftotext "$T/l.pdf" - | grep -q 'baseline' && pdftotext "$T/l.pdf" - | grep -q 'none pinned' || fail "a report without a baseline says none is pinned"
pdftotext "$T/l.pdf" - | grep -q 'What changed' && fail "a report without a baseline has a page of what changed"
finish
