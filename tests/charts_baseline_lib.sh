# tests/charts_baseline_lib.sh - what the tests of the baseline's charts
# share (after tests/lib.sh and scratch): a stand-in gnuplot that keeps each
# script it is given as $T/gp/script.N (N from 0, in order), and the check
# of a 2-D chart's baseline series.
mkdir "$T/bin" "$T/gp"
cat > "$T/bin/gnuplot" <<EOF2
#!/bin/sh
n=\$(ls "$T"/gp 2>/dev/null | wc -l)
cat > "$T/gp/script.\$n"
echo "kinestat-terminal: dumb" >&2
echo "a text chart"
EOF2
chmod +x "$T/bin/gnuplot"
# kinestat with the stand-in and no window
fake() { env -u DISPLAY -u WAYLAND_DISPLAY PATH="$T/bin:$PATH" "$@"; }
# baseline_series NAME SCRIPT MIN: each baseline series of the gnuplot
# script after its curve, dashed, in its curve's colour, on its axis, its
# key entry "..., baseline", no live curve dashed, at least MIN of them
baseline_series() {
  awk -v c="$1" -v min="$3" '/^plot |^     \$data/ {
      line = $0; col = ""; if (match(line, /lc rgb .#[0-9a-f]+./)) col = substr(line, RSTART + 8, 7)
      ax = line ~ /axes x1y2/ ? 2 : 1
      if (line ~ /, baseline/) {
        if (line !~ / dt 2 /) { print c ": a baseline not dashed: " line; bad = 1 }
        if (col != pcol || ax != pax) { print c ": a baseline not in its curve colour or axis: " line; bad = 1 }
        nb++
      } else { pcol = col; pax = ax; if (line ~ / dt 2 /) { print c ": a live curve dashed"; bad = 1 } }
    } END { if (nb < min) { print c ": " nb + 0 " baseline series"; bad = 1 } exit bad }' "$2"
}
