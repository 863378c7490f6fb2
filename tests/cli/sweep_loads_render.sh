# plot sweep loads as a real gnuplot renders it: a PNG of the four wheel
# loads against AY to lift-off that is not blank (dark pixels, as gnuplot
# reads the PNG back), and with a baseline pinned an SVG whose key names
# "wheel load FL, baseline" ... and whose baseline curves are dashed.
. tests/lib.sh
need gnuplot
gnuplot -e 'set terminal' 2>&1 | grep -q pngcairo || { echo "skipped: this gnuplot has no pngcairo"; exit 77; }
scratch sweep_loads_render
export KINESTAT_INIT=
expect_exit 0 $KS -v $V -e 'sweep ay 0 10 1' -e "plot sweep loads to $T/l.png size 800x600"
[ "$(head -c 4 "$T/l.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "plot sweep loads: not a PNG"
gnuplot -e "set table '$T/l.txt'; plot '$T/l.png' binary filetype=png with rgbimage" 2>/dev/null
d=$(awk 'NF >= 5 && $3 < 200 { n++ } END { print n + 0 }' "$T/l.txt")
[ "$d" -gt 2000 ] || fail "plot sweep loads: the PNG is blank ($d dark pixels)"
expect_exit 0 $KS -v $V -e baseline -e 'set front.N3 dz=+28' -e 'sweep ax -6 6 1' -e "plot sweep loads to $T/b.svg"
for k in FL FR RL RR; do
  grep -q "wheel load $k, baseline" "$T/b.svg" || fail "the SVG's key has no 'wheel load $k, baseline'"
done
grep -q 'stroke-dasharray' "$T/b.svg" || fail "the SVG has no dashed curve"
grep -q 'no wheel lifts off' "$T/b.svg" || fail "the SVG's key does not say no wheel lifts off"
finish
