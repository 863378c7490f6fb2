# The man page's examples of plot, sweep and export run, exit 0 and write
# the files they name, so the page shows nothing that does not work
. tests/lib.sh
need gnuplot
n=0
sed -n '/^\.SH EXAMPLES/,/^\.SH /p' man/kinestat.1.in | grep -E "^kinestat .*-e '(plot|sweep|export) " |
  sed -e 's/\\-/-/g' > /tmp/ks_man.$$
while IFS= read -r line; do
  n=$((n + 1))
  for f in $(echo "$line" | grep -oE '/tmp/[a-z0-9]+\.(png|svg|pdf|csv)'); do rm -f "$f"; done
  eval "\"\$KS\" ${line#kinestat }" > /tmp/ks_out.$$ 2>/tmp/ks_err.$$ || fail "man example fails: $line ($(head -c 200 /tmp/ks_err.$$))"
  for f in $(echo "$line" | grep -oE '/tmp/[a-z0-9]+\.(png|svg|pdf|csv)'); do
    [ -s "$f" ] || fail "man example wrote no $f: $line"
    rm -f "$f"
  done
done < /tmp/ks_man.$$
rm -f /tmp/ks_man.$$
[ "$n" -ge 5 ] || fail "only $n plot/sweep/export examples found in the man page"
finish
