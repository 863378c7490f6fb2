# Ctrl-C while gnuplot is stuck: a gnuplot (a stand-in on PATH) that never
# reads its input and never ends.  Ctrl-C stops the chart with
# "interrupted", gnuplot is killed, the workbench goes on with its model
# as it was, a file's chart is left as it was, and -e exits 130.  Two
# cases: a small chart, whose script fits in the pipe (kinestat waits for
# gnuplot to end), and one of 10001 rows, whose script does not (kinestat
# waits to write).  A real Ctrl-C signals the whole foreground process
# group, gnuplot too; here the stand-in sends SIGINT to kinestat once it
# has started (an event, not a delay), and kinestat handles it wherever it
# is: before it writes, while it writes, or while it waits.
. tests/lib.sh
scratch plot_interrupt
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF
#!/bin/sh
echo \$\$ >> "$T/gnuplot.pids"
kill -s INT "\$PPID"
exec sleep 3600
EOF
chmod +x "$T/bin/gnuplot"
# none_left: every gnuplot started was killed and reaped
none_left() {
  while read -r p; do
    kill -0 "$p" 2>/dev/null && { fail "gnuplot $p still runs"; kill -KILL "$p"; }
  done < "$T/gnuplot.pids"
}
# (an old chart: a PNG's signature, which a chart may replace)
printf '\211PNG\r\n\032\nold chart\n' > "$T/chart.png"; cp "$T/chart.png" "$T/chart.old"
# (timeout: before the fix the workbench waited for gnuplot for ever)
printf '%s\n' 'corner 3' 'plot roll' 'print("after the small chart")' 'plot travel front -50 50 0.01' \
  'print("after the large chart")' "plot roll to $T/chart.png" \
  'print(string.format("K FL %.3f", kinestat.show("corners").corners.FL.K))' > "$T/in"
expect_exit 1 env PATH="$T/bin:$PATH" timeout 60 "$KS" "$V" < "$T/in"
[ "$(grep -c 'plot: interrupted (Ctrl-C) before gnuplot (.*) finished the chart: it was stopped' /tmp/ks_err.$$)" = 3 ] ||
  fail "not three charts interrupted: $(err)"
expect_err_match "plot: interrupted \(Ctrl-C\) before gnuplot \($T/bin/gnuplot\) finished the chart: it was stopped; '$T/chart.png' is unchanged"
grep -q 'did not finish the chart' /tmp/ks_err.$$ && fail "a chart said 'did not finish' instead of interrupted: $(err)"
expect_out_match '^after the small chart$'
expect_out_match '^after the large chart$'
expect_out_match '^K FL 22\.187$'
cmp -s "$T/chart.png" "$T/chart.old" || fail "the interrupted chart replaced the file"
[ "$(wc -l < "$T/gnuplot.pids")" = 3 ] || fail "gnuplot was not started three times: $(cat "$T/gnuplot.pids")"
none_left
# batch: the interrupted -e line is the last one run, exit 130
: > "$T/gnuplot.pids"
expect_exit 130 env PATH="$T/bin:$PATH" timeout 60 "$KS" -v "$V" -e 'plot travel front -50 50 0.01' -e 'show vehicle'
expect_err_match "interrupted \(Ctrl-C\) in -e 'plot travel front -50 50 0\.01'; the lines after it were not run"
grep -q '^mass' /tmp/ks_out.$$ && fail "batch: the -e line after the interrupted chart ran"
none_left
finish
