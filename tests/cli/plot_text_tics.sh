# A chart drawn as text in the terminal (gnuplot's dumb, 80x24) has tic
# labels that read as numbers: at most one a row (gnuplot's own step put
# -5 and -10 on one row of plot cg's panel, read as "--5", and 899.8 beside
# 900 as "8 900"); its key below the plot leaves the x axis's labels and
# title clear; plot cg keeps CG y on the first axis.
. tests/lib.sh
need gnuplot
scratch plot_text_tics
# the labels left of the frame and right of it, one a line, of the chart's
# text (a row of a panel: its frame at both ends)
labels() { # FILE
  awk '/^chart *$/ { on = 1; next } on && /^[^ ]/ { on = 0 } on' "$1" > "$1.text"
  awk '!/[|+].*[|+]/ { next }
       { i = match($0, /[|+]/)
         l = substr($0, 1, i - 1); gsub(/^ +| +$/, "", l); if (l != "") print l
         r = $0; sub(/.*[|+]/, "", r); gsub(/^ +| +$/, "", r); if (r != "") print r }' "$1.text"
}
for c in "corner 3|plot cg" "corner 3|plot roll" "corner 3|plot springs" "|plot travel FL -60 60 10" \
         "|plot loads 0 7 1" "|sweep front.N3 z 600 750 10|plot sweep" "|plot gradient 0 7 1"; do
  pre=${c%%|*}; rest=${c#*|}
  set --
  [ -n "$pre" ] && set -- -e "$pre"
  case $rest in *"|"*) set -- "$@" -e "${rest%%|*}"; rest=${rest#*|} ;; esac
  expect_exit 0 env COLUMNS=80 LINES=25 $KS -v $V "$@" -e "$rest to terminal"
  out > "$T/chart"
  grep -q '^gnuplot terminal *dumb' "$T/chart" || { fail "$rest: not drawn by dumb: $(grep terminal "$T/chart")"; continue; }
  n=$(labels "$T/chart" | wc -l)
  [ "$n" -ge 4 ] || fail "$rest: only $n tic labels: $(head -30 "$T/chart.text")"
  bad=$(labels "$T/chart" | grep -Ev '^-?[0-9]*\.?[0-9]+(e[-+]?[0-9]+)?$' | head -3 | tr '\n' ' ')
  [ -z "$bad" ] || fail "$rest: tic labels that are no number: $bad"
done
# plot cg: the x axis's labels and its title under the last panel, clear of the key
expect_exit 0 env COLUMNS=80 LINES=25 $KS -v $V -e 'corner 3' -e 'plot cg to terminal'
out > "$T/cg"
labels "$T/cg" > /dev/null
grep -Eq '^ +0 +1 +2 +3 +4 +5 +6 *$' "$T/cg.text" || fail "plot cg: the iterations 0 .. 6 under the axis: $(cat "$T/cg.text")"
grep -Eq '^ +iteration *$' "$T/cg.text" || fail "plot cg: no x axis title: $(cat "$T/cg.text")"
grep -q 'CG x (mm, right axis)' "$T/cg.text" && grep -q 'CG y (mm) ' "$T/cg.text" && ! grep -q 'CG y (mm, right axis)' "$T/cg.text" ||
  fail "plot cg: CG x on the right axis and CG y on the left: $(grep 'CG' "$T/cg.text")"
# the key gives each curve's unit (the dumb terminal writes no vertical y
# axis title), and which curves the right axis is
expect_exit 0 env COLUMNS=80 LINES=25 $KS -v $V -e 'corner 3' -e 'plot roll to terminal'
expect_out_match ' roll \(deg\) \*+G\*+ +pitch \(deg, right axis\) #+G#+'
expect_exit 0 env COLUMNS=80 LINES=25 $KS -v $V -e 'plot loads 0 4 2 to terminal'
expect_out_match 'roll stiffness front \(N m/deg\)'
expect_out_match 'load transfer front \(N\)'
# a note in the key (plot gradient's gradient, plot loads' lift-off) is its
# words alone: no point marker after it (gnuplot's dumb drew pt -1 as "?"), apart
# from the sample before it
for c in "plot gradient 0 4 2|roll gradient [0-9.]+ deg/g" "plot loads 0 4 2|no wheel lifts off"; do
  expect_exit 0 env COLUMNS=80 LINES=25 $KS -v $V -e "${c%%|*} to terminal"
  out | grep -Eq "${c#*|} *$" || fail "${c%%|*}: the note is not the key's last words: $(out | grep -E "${c#*|}")"
  out | grep -Eq "[*#]  +${c#*|}" || out | grep -Eq "^ +${c#*|}" || fail "${c%%|*}: the note runs into a sample: $(out | grep -E "${c#*|}")"
done
finish
