#!/bin/sh
# The man page's examples of opt strut and table6.lua run and exit 0.
. tests/lib.sh
n=0
sed -n '/^\.SH EXAMPLES/,/^\.SH /p' man/kinestat.1.in | grep -E '^kinestat .*(opt strut|table6)' |
  sed -e 's/\\-/-/g' > /tmp/ks_man.$$
while IFS= read -r line; do
  n=$((n + 1))
  eval "\"\$KS\" ${line#kinestat }" > /dev/null 2>/tmp/ks_err.$$ || fail "man example fails: $line ($(head -c 200 /tmp/ks_err.$$))"
done < /tmp/ks_man.$$
rm -f /tmp/ks_man.$$
[ "$n" -ge 4 ] || fail "only $n opt examples found in the man page"
finish
