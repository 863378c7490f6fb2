#!/bin/sh
# tests/cli/readme_charts.sh - the examples of README.md and man/guide/*.md
# that draw a chart (a "$ kinestat ... -e 'plot ...'" block) print what the
# page shows; they need gnuplot.  readme.sh runs all the other examples.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need gnuplot
README_CHARTS=1 sh tests/cli/readme.sh
