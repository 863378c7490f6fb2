#!/bin/sh
# scripts/guide-pictures.sh [DIR] - draw the overlay charts of the guide's
# charts chapter (man/guide/charts.md) and the synthesis chapter into DIR (default man/guide/pictures):
# the paper's vehicle pinned as the baseline, then its front strut tops raised
# 28 mm, its front lower arms' pivots 15 mm and its tie rods' inner points
# 10 mm, each chart with the
# baseline's curves dashed beside the changed design's (the g-g contours, the
# linkage, the cornering iterations at 5 m/s^2 too, and the histogram of the
# roll at 5 m/s^2 with both nominals marked).  PNG by gnuplot's
# pngcairo, 800x500.  And the report chapter's (man/guide/report.md): the
# first chart page of the K&C report of the paper's vehicle pinned, its
# front tie rods' inner points raised 10 mm, as pdftoppm renders it at 70
# dpi (818x579).  KS names the kinestat to run (default build/kinestat).
set -e
dir=${1:-man/guide/pictures}
ks=${KS:-build/kinestat}
mkdir -p "$dir"
"$ks" -v vehicles/zhou2020.lua -e baseline -e 'set front.N3 dz=+28' -e 'set front.N91 dz=+15' \
  -e 'set front.N92 dz=+15' -e 'set front.N7 dz=+10' \
  -e "plot travel front -60 60 5 to $dir/travel-baseline.png size 800x500" \
  -e "plot steer -40 40 4 to $dir/steer-baseline.png size 800x500" \
  -e "plot gradient 0 7 to $dir/gradient-baseline.png size 800x500" \
  -e "plot loads 0 9 to $dir/loads-baseline.png size 800x500" \
  -e "plot gg 6 6 1 to $dir/gg-baseline.png size 800x500" \
  -e "plot geometry FL to $dir/geometry-baseline.png size 800x500" \
  -e 'corner 5' -e "plot roll to $dir/roll-baseline.png size 800x500" \
  -e 'mc 300 tol=0.5 quantities=roll ay=5' -e "plot mc roll to $dir/mc-baseline.png size 800x500" > /dev/null
# the hardpoint synthesis chapter's (man/guide/synthesis.md): bump steer within
# +-0.002 deg/mm over +-40 mm of travel by the tie rods' inner points, before
# and after
"$ks" -v vehicles/zhou2020.lua \
  -e 'opt points=front.N7.yz targets=bump_steer_deg_per_mm=0+-0.002 over=travel -40 40 10' \
  -e "plot opt to $dir/synthesis.png size 800x500" > /dev/null
# the report chapter's: the page of the front axle's camber, toe, caster and
# KPI against bump (the first that names it)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$dir/report"
"$ks" -v vehicles/zhou2020.lua -e baseline -e 'set front.N7 dz=+10' -e "report $tmp/r.pdf" > /dev/null
n=$(pdfinfo "$tmp/r.pdf" | sed -n 's/^Pages: *//p')
p=1
while [ "$p" -le "$n" ] && ! pdftotext -f "$p" -l "$p" "$tmp/r.pdf" - | grep -q 'wheel travel of the front axle, bump'; do
  p=$((p + 1))
done
[ "$p" -le "$n" ] || { echo "guide-pictures.sh: no chart page of the front axle against bump" >&2; exit 1; }
pdftoppm -png -r 70 -f "$p" -l "$p" -singlefile "$tmp/r.pdf" "$dir/report/chart-page"
