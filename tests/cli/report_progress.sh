# report's progress on a terminal (stderr a tty, through script(1)): with
# the tests' hook showing every step (KINESTAT_TEST_PROGRESS_MS=0), each of
# its 24 sections (25 with a baseline: compare's) is announced in order with
# its command line and the share done before it; the record is written to
# stdout as without a terminal.
. tests/lib.sh
need gnuplot pdfunite script
scratch report_progress
export KINESTAT_INIT=
KINESTAT_TEST_PROGRESS_MS=0 script -qec "'$KSABS' -v '$VABS' -e baseline -e 'report $T/p.pdf' > '$T/out'" /dev/null \
  > "$T/tty" 2>&1 || fail "script: $(head -c 300 "$T/tty")"
tr '\r' '\n' < "$T/tty" | sed 's/\x1b\[K//g' | grep -a '^report: ' > "$T/steps"
[ "$(wc -l < "$T/steps")" = 25 ] || fail "$(wc -l < "$T/steps") progress lines, want 25: $(head -c 300 "$T/steps")"
sed -n 1p "$T/steps" | grep -qx 'report: 1 of 25: show vehicle   0%' || fail "the first step: $(sed -n 1p "$T/steps")"
sed -n 4p "$T/steps" | grep -qx 'report: 4 of 25: plot travel front -50 50 5 camber toe caster kpi  12%' || fail "the 4th step: $(sed -n 4p "$T/steps")"
sed -n 17p "$T/steps" | grep -qx 'report: 17 of 25: forces  64%' || fail "the 17th step: $(sed -n 17p "$T/steps")"
sed -n 25p "$T/steps" | grep -qx 'report: 25 of 25: compare 3  96%' || fail "the last step: $(sed -n 25p "$T/steps")"
grep -q '^pages  ' "$T/out" || fail "no record on stdout: $(head -c 300 "$T/out")"
finish
