# What a reviewer marks on kinestat's charts, each read from the gnuplot
# script kinestat writes (a stand-in gnuplot keeps it and writes an empty
# PNG) or from a real gnuplot's text chart:
# - plot gradient (roll against AY): its key below the plot (beside it, it
#   took a third of the image), its second axis (the pitch) labelled, its
#   title the vehicle's name (every chart's is), not "model paper" alone;
# - plot loads: both axles' roll stiffness on one axis from 0 (two axes
#   autoscaled apart crossed the curves of a front 4x the rear), the AY past
#   the lift-off shaded and marked;
# - charts of two or more panels: margins of fixed widths, so that the x
#   axes line up (charts_render.sh: a real gnuplot's frames at the same columns);
# - plot geometry: its key clear of the picture (below, it ran off the left
#   edge), the heights' tics from 0 (a tic at -200 met the x tic -2000 as
#   "-200-2000"), every other point's name on the other side (wheel_center
#   and spindle read "whesepindleter");
# - plot steer: the steer angle's sign on its axis.
. tests/lib.sh
scratch charts_defects
export KINESTAT_INIT=
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF2
#!/bin/sh
cat > "$T/script"
printf '\211PNG\r\n\032\n\0\0\0\0IEND\256\102\140\202' >&3
echo "kinestat-terminal: pngcairo" >&2
EOF2
chmod +x "$T/bin/gnuplot"
fake() { env -u DISPLAY -u WAYLAND_DISPLAY PATH="$T/bin:$PATH" "$@"; }
name='Zhou, Kim & Choi 2020, Tables 1-3'
# plot gradient
expect_exit 0 fake "$KS" -v "$V" -e "plot gradient 0 8 to $T/g.png"
grep -q '^set key below' "$T/script" || fail "gradient: the key beside the plot: $(grep 'set key' "$T/script")"
grep -q "^set y2label 'pitch (deg)'" "$T/script" || fail "gradient: the pitch axis has no label: $(grep y2label "$T/script")"
grep -q "^set title '$name: roll and pitch against lateral" "$T/script" ||
  fail "gradient: the title does not name the vehicle: $(grep 'set title' "$T/script")"
for c in "plot loads 0 9" "plot pitch -5 5" "plot forces FL ay 0 5" "plot travel FL -50 50 10" "corner 3|plot roll"; do
  pre=${c%%|*}; [ "$pre" = "$c" ] && pre='show vehicle'
  expect_exit 0 fake "$KS" -v "$V" -e "$pre" -e "${c#*|} to $T/c.png"
  grep -q "^set \(multiplot.*\)\?title '$name: " "$T/script" || fail "${c#*|}: the title does not name the vehicle: $(grep 'title' "$T/script" | head -1)"
done
# plot loads 0 9: one axis from 0 for the roll stiffness, the lift-off at 8.5 m/s^2 marked
expect_exit 0 fake "$KS" -v "$V" -e "plot loads 0 9 to $T/l.png"
awk '/^plot / { p++ } p == 0 && /^set yrange \[0:\*\]$/ { z = 1 } p == 1 && /axes x1y2/ { y2 = 1 }
     END { exit !(z && !y2) }' "$T/script" || fail "loads: the roll stiffness not on one axis from 0: $(grep -E 'yrange|x1y2' "$T/script")"
grep -q '^set arrow 1 from 8.5, graph 0 to 8.5, graph 1 nohead' "$T/script" || fail "loads: the lift-off not marked: $(grep arrow "$T/script")"
grep -q '^set object 1 rect from 8.5, graph 0 to graph 1, graph 1' "$T/script" || fail "loads: the AY past the lift-off not shaded"
grep -q "^set label 1 'lift-off between 8 and 8.5 m/s^2: not physical beyond' at 8.5" "$T/script" || fail "loads: the lift-off's label"
# fixed margins before the panels
for c in "plot loads 0 9" "plot travel FL -50 50 10" "plot steer -40 40 5"; do
  expect_exit 0 fake "$KS" -v "$V" -e "$c to $T/c.png"
  awk '/^set lmargin [0-9]+$/ { l = NR } /^set rmargin [0-9]+$/ { r = NR } /^set multiplot/ { m = NR }
       END { exit !(l && r && l < m && r < m) }' "$T/script" || fail "$c: no fixed margins: $(grep margin "$T/script")"
done
# plot steer: the sign of the steer angle
expect_exit 0 fake "$KS" -v "$V" -e "plot steer -40 40 5 to $T/s.png"
grep -q "^set ylabel 'steer angle (deg, > 0 to the left)'" "$T/script" || fail "steer: no sign on the angle's axis: $(grep ylabel "$T/script")"
# plot geometry
for v in 3d top; do
  expect_exit 0 fake "$KS" -v "$V" -e "plot geometry FL view=$v to $T/geo.png"
  grep -q '^set key below' "$T/script" && fail "geometry $v: the key below the picture (it ran off the left edge)"
  grep -q '^set ztics 0,200$' "$T/script" || fail "geometry $v: the heights' tics: $(grep ztics "$T/script")"
done
grep -q 'every 2 with labels left offset 0.8,0.6' "$T/script" && grep -q 'every 2::1 with labels right offset -0.8,-0.6' "$T/script" ||
  fail "geometry: the points' names all on one side: $(grep labels "$T/script")"
finish
