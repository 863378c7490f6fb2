# plot to a window where gnuplot has no window terminal (gnuplot-nox, which
# scripts/install-deps installs): the chart comes to the terminal instead,
# dumb, sized by COLUMNS and LINES
. tests/lib.sh
need gnuplot
if echo 'print GPVAL_TERMINALS' | gnuplot 2>&1 | grep -Eq ' (qt|wxt|x11) '; then
  echo "skipped: gnuplot-nox is not installed (this gnuplot has window terminals)"; exit 77
fi
expect_exit 0 env DISPLAY=:42 COLUMNS=80 LINES=25 $KS -v $V -e 'corner 3' -e 'plot roll'
expect_out_match '^written to +terminal'
expect_out_match '^gnuplot terminal +dumb'
expect_out_match '^size \(characters\) +80 +23'
finish
