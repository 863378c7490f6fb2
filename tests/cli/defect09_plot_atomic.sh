#!/bin/sh
# tests/cli/defect09_plot_atomic.sh - plot ... to FILE replaces the old
# chart only with a whole new one (written beside it and renamed, as save
# does): a gnuplot that stops short (a full disk: it may not even say so) or
# is killed leaves the old chart as it was, no stray file, and a message
# instead of "written to".
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect09
need gnuplot
# (old charts: files of each format, which a chart may replace)
printf '\211PNG\r\n\032\nthe old chart\n' > "$T/old.png"; printf '<svg>the old chart</svg>\n' > "$T/old.svg"
printf '%%PDF-1.5 the old chart\n' > "$T/old.pdf"
for f in png svg pdf; do cp "$T/old.$f" "$T/was.$f"; done
chmod 640 "$T/old.png"
# a gnuplot that writes half a chart and exits 0, as one on a full disk can
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<'EOS'
#!/bin/sh
cat > /dev/null
printf '\211PNG\r\n\032\n half a chart' > /dev/fd/3
echo "kinestat-terminal: pngcairo" >&2
exit 0
EOS
chmod +x "$T/bin/gnuplot"
for f in png svg pdf; do
  expect_exit 1 env PATH="$T/bin:$PATH" "$KS" -v "$V" -e 'corner 3' -e "plot roll to $T/old.$f"
  expect_err_match "^kinestat: plot: gnuplot's chart for '$T/old.$f' is incomplete \(is the disk full\?\): the file is unchanged$"
  cmp -s "$T/old.$f" "$T/was.$f" || fail "$f: the old chart was changed"
  out | grep -q 'written to' && fail "$f: says 'written to'"
done
[ "$(mode "$T/old.png")" = 640 ] || fail "the old chart's mode changed"
# the real gnuplot, killed for a file beyond its size limit (SIGXFSZ)
( ulimit -f 8; "$KS" -v "$V" -e 'corner 3' -e "plot roll to $T/old.png size 2000x2000" > "$T/out" 2> "$T/err" ); rc=$?
[ "$rc" = 1 ] || fail "a killed gnuplot: exit $rc, want 1"
grep -q "^kinestat: plot: gnuplot (.*) was killed by signal" "$T/err" || fail "a killed gnuplot: $(cat "$T/err")"
cmp -s "$T/old.png" "$T/was.png" || fail "a killed gnuplot changed the old chart"
# no new file left behind, whatever failed
[ -z "$(ls -A "$T" | grep -v '^\(\(old\|was\)\.\(png\|svg\|pdf\)\|bin\|out\|err\|history\)$')" ] || fail "stray files: $(ls -A "$T")"
# and a good chart replaces the old one, keeping its mode
expect_exit 0 "$KS" -v "$V" -e 'corner 3' -e "plot roll to $T/old.png"
[ "$(head -c 4 "$T/old.png" | od -An -c | tr -d ' ')" = '211PNG' ] || fail "the new chart is no PNG"
[ "$(mode "$T/old.png")" = 640 ] || fail "the new chart did not keep the mode"
finish
