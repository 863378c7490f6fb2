#!/bin/sh
# tests/cli/startup_libs.sh - what a start loads (man/guide/speed.md): the
# program needs only the C library and libm at start.  Lua, readline,
# ncurses, json-c and LAPACK are linked in, the Fortran run-time library is
# not linked at all (its start-up costs page faults: src/core/linalg.c), and
# NLopt is opened when an optimisation first runs (src/core/nlopt_loader.c):
# `opt` still finds it, and a run that optimises nothing never opens it.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need objdump nm
needed=$(objdump -p "$KS" | awk '$1 == "NEEDED" { print $2 }' | sort | tr '\n' ' ')
case "$needed" in
  "ld-linux-x86-64.so.2 libc.so.6 libm.so.6 " | "libc.so.6 libm.so.6 ") ;;
  *) fail "the program needs more than libc and libm at start: $needed" ;;
esac
nm "$KS" 2>/dev/null | grep -q '_gfortrani_init_units' && fail "the Fortran run-time library is linked (its I/O units' set-up runs at every start)"
# the optimiser opens NLopt when it runs, and only then (the dynamic
# linker's own account of the libraries it opened)
LD_DEBUG=files "$KS" -v vehicles/zhou2020.lua -e 'opt strut front' > /tmp/ks_startup_opt.$$ 2>&1
grep -q 'file=libnlopt' /tmp/ks_startup_opt.$$ || fail "opt strut front did not open NLopt: $(tail -3 /tmp/ks_startup_opt.$$)"
grep -Eq '^K after \(eq\. 36\) +29\.19[0-9]* +N/mm$' /tmp/ks_startup_opt.$$ || fail "opt strut front: no K after of 29.19 N/mm (Table 6): $(grep K /tmp/ks_startup_opt.$$)"
LD_DEBUG=files "$KS" -v vehicles/zhou2020.lua -e 'corner 3.0' > /tmp/ks_startup_corner.$$ 2>&1
grep -q 'file=libnlopt' /tmp/ks_startup_corner.$$ && fail "corner 3.0 opened NLopt"
grep -Eq '^roll +3\.0526 +deg$' /tmp/ks_startup_corner.$$ || fail "corner 3.0: no roll of 3.0526 deg (3.053 of the cornering table): $(grep -i roll /tmp/ks_startup_corner.$$ | head -2)"
rm -f /tmp/ks_startup_opt.$$ /tmp/ks_startup_corner.$$
finish
