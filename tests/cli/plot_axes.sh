# Every axis of a chart named by its curves and their unit, and a second
# axis only where gnuplot can draw one:
# - plot travel front ... anti_braking anti_traction (the front axle is not
#   driven: its anti-traction has no value) failed in gnuplot with "all
#   points y2 value undefined": it draws, the curve of no values on the
#   first axis and "(no values)" in its key; so does any quantity beside
#   one of no values, and one of no values alone;
# - which curves go on a panel's second axis, checked against the data
#   (the exported CSV): those whose largest |value| is below a fifth of the
#   panel's largest (camber and toe beside caster and KPI), never one of no
#   values or a constant;
# - each axis labelled by its curves and unit ('caster, kingpin inclination
#   (deg)' and 'camber, toe (+ in) (deg)'), never "right axis", in the
#   script of every chart the report draws (to a PDF: fonts of 11 pt, the
#   title 14 pt).
. tests/lib.sh
need gnuplot
scratch plot_axes
export KINESTAT_INIT=
# a real gnuplot: the charts draw
for q in "front -50 50 5 anti_braking anti_traction" "front -50 50 5 anti_traction" \
    "front -50 50 10 camber anti_traction roll_centre" "rear -50 50 5 anti_braking anti_traction" \
    "front -50 50 10 anti_traction anti_braking track_change"; do
  rm -f "$T/a.png"
  expect_exit 0 env -u DISPLAY -u WAYLAND_DISPLAY "$KS" -v "$V" -e "plot travel $q to $T/a.png"
  [ "$(head -c 4 "$T/a.png" 2>/dev/null | od -An -c | tr -d ' ')" = '211PNG' ] || fail "plot travel $q: no PNG: $(err)"
done
expect_exit 0 env -u DISPLAY -u WAYLAND_DISPLAY "$KS" -v "$V" -e "plot travel front -50 50 5 anti_braking anti_traction to terminal size 80x24"
expect_out_match 'anti, traction: .*\(no values\)'

# a stand-in gnuplot keeps the script
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF2
#!/bin/sh
cat > "$T/script"
case "\$(grep '^set terminal' "$T/script")" in
*pdfcairo*) printf '%%PDF-1.4\n%%%%EOF\n' >&3; echo "kinestat-terminal: pdfcairo" >&2 ;;
*) printf '\211PNG\r\n\032\n\0\0\0\0IEND\256\102\140\202' >&3; echo "kinestat-terminal: pngcairo" >&2 ;;
esac
EOF2
chmod +x "$T/bin/gnuplot"
fake() { env -u DISPLAY -u WAYLAND_DISPLAY PATH="$T/bin:$PATH" "$@"; }
# the columns on the second axis, from the script: "3 4"
y2cols() { sed -n 's/.*using 1:\([0-9]*\) axes x1y2 .*/\1/p' "$T/script" | sort -n | tr '\n' ' '; }
# ... and from the data: the columns whose largest |value| is below a fifth
# of the largest of those of their unit (the CSV's header gives each
# column's unit as its suffix), not constant, with a value
y2data() {
  awk -F, 'NR == 1 { for (i = 2; i <= NF; i++) { u[i] = $i; sub(/.*_/, "", u[i]) } next }
    { for (i = 2; i <= NF; i++) if ($i != "") { v = $i < 0 ? -$i : $i; if (!(i in big) || v > big[i]) big[i] = v
        if (!(i in lo) || $i < lo[i]) lo[i] = $i; if (!(i in hi) || $i > hi[i]) hi[i] = $i } }
    END { for (i in big) if (big[i] > most[u[i]]) most[u[i]] = big[i]
      for (i in big) if (hi[i] - lo[i] > 1e-9 * (big[i] > 1 ? big[i] : 1) && big[i] < 0.2 * most[u[i]]) print i }' "$1" |
    sort -n | tr '\n' ' '
}
for q in "front -50 50 5 camber toe caster kpi" "front -50 50 5 anti_braking anti_traction" \
    "rear -50 50 5 camber toe caster kpi scrub" "front -50 50 5 camber toe roll_centre mode=roll" \
    "front -50 50 10 camber anti_traction toe bump_steer"; do
  expect_exit 0 fake "$KS" -v "$V" -e "plot travel $q to $T/c.pdf size 1169x827" -e "export travel $q to $T/c.csv"
  [ "$(y2cols)" = "$(y2data "$T/c.csv")" ] || fail "plot travel $q: the second axis holds columns '$(y2cols)', the data says '$(y2data "$T/c.csv")'"
done
# the figures behind it: the front's caster 3.01..3.92 and KPI 8.07..9.26
# deg keep the first axis, camber (|0.78|) and toe (|0.32|) go on the second
expect_exit 0 fake "$KS" -v "$V" -e "plot travel front -50 50 5 camber toe caster kpi to $T/c.pdf size 1169x827"
[ "$(y2cols)" = "2 3 " ] || fail "camber and toe are not the second axis's: '$(y2cols)'"
grep -q "^set ylabel 'caster, kingpin inclination (deg)'$" "$T/script" || fail "the first axis: $(grep ylabel "$T/script")"
grep -q "^set y2label 'camber, toe (+ in) (deg)'$" "$T/script" || fail "the second axis: $(grep y2label "$T/script")"
grep -q "^set terminal pdfcairo size 11.69in,8.27in noenhanced font 'Sans,11'$" "$T/script" ||
  fail "the PDF's font: $(grep terminal "$T/script")"
grep -q "^set title '.*wheel travel of the front axle, bump (FL leads)' font ',14'$" "$T/script" ||
  fail "the PDF's title font: $(grep 'set title' "$T/script")"
# a quantity of no values: on the first axis, said so in the key
expect_exit 0 fake "$KS" -v "$V" -e "plot travel front -50 50 5 anti_braking anti_traction to $T/c.png"
grep -q "using 1:3 with .* title 'anti, traction: lift (front), squat (rear) (no values)'" "$T/script" || fail "the anti-traction: $(grep using "$T/script")"
grep -q 'x1y2' "$T/script" && fail "a second axis for a curve of no values: $(grep x1y2 "$T/script")"
expect_exit 0 fake "$KS" -v "$V" -e "plot travel front -50 50 5 anti_traction to $T/c.png"
grep -q '^set yrange \[-1:1\]$' "$T/script" || fail "a panel of no values has no range of its own"

# every chart the report draws: each panel's axes labelled, none "right axis"
for c in "travel front -50 50 5 camber toe caster kpi" "travel front -50 50 5 scrub roll_centre" \
    "travel rear -50 50 5 camber toe roll_centre mode=roll" "steer -40 40 5" "gradient 0 8" "loads 0 8" \
    "pitch -6 6" "forces FL ay 0 8" "sweep|ay 0 8 0.5" "sweep|ax -6 6 0.5" "cg|corner 3" "roll|corner 3"; do
  pre=${c#*|}; [ "$pre" = "$c" ] && pre='show vehicle'
  [ "$pre" = "${pre#ay}" ] && [ "$pre" = "${pre#ax}" ] || pre="sweep $pre"
  expect_exit 0 fake "$KS" -v "$V" -e "$pre" -e "plot ${c%%|*} to $T/c.pdf size 1169x827"
  grep -qi 'right axis' "$T/script" && fail "$c: 'right axis': $(grep -i 'right axis' "$T/script")"
  awk -v c="$c" '/^set ylabel / { y = $0 } /^set y2label / { y2 = $0 } /^unset y2tics/ { two = 0 } /^set y2tics/ { two = 1 }
    /^plot / { if (y == "set ylabel '\'''\''" || y == "") { print c ": a panel without a y label"; bad = 1 }
               if (two && y2 == "set y2label '\'''\''") { print c ": a second axis without a label"; bad = 1 } }
    END { exit bad }' "$T/script" >> "$T/bad" || fail "$(tail -1 "$T/bad")"
done

# every chart as SVG (800x600): each text's anchor inside the image, at
# least 4 pixels from its edges (plot screw FL's x tics sat at y 602.9 of
# 600, off the foot)
expect_exit 0 env -u DISPLAY -u WAYLAND_DISPLAY "$KS" -v "$V" -e 'corner 3' -e 'sweep ay 0 8 0.5' -e 'mc 100 tol=1' \
  -e "plot roll to $T/roll.svg" -e "plot cg to $T/cg.svg" -e "plot springs to $T/springs.svg" \
  -e "plot gradient 0 8 to $T/gradient.svg" -e "plot loads 0 9 to $T/loads.svg" -e "plot pitch -6 6 to $T/pitch.svg" \
  -e "plot travel front -50 50 5 camber toe caster kpi to $T/travel.svg" -e "plot steer -40 40 5 to $T/steer.svg" \
  -e "plot gg 6 6 to $T/gg.svg" -e "plot forces FL ay 0 8 to $T/forces.svg" -e "plot sweep to $T/sweep.svg" \
  -e "plot mc to $T/mc.svg" -e "plot geometry to $T/geometry.svg" -e "plot geometry FL view=top to $T/top.svg" \
  -e "plot screw FL to $T/screw.svg"
for f in roll cg springs gradient loads pitch travel steer gg forces sweep mc geometry top screw; do
  grep -o 'translate([-0-9.]*,[-0-9.]*)' "$T/$f.svg" | tr '(,)' '   ' |
    awk -v f="$f" '$2 < 4 || $2 > 796 || $3 < 4 || $3 > 596 { print f ": a text at " $2 ", " $3 " of 800x600"; bad = 1; exit }
      END { exit bad }' >> "$T/bad" || fail "$(tail -1 "$T/bad")"
done
finish
