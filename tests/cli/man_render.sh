# the man page renders without a warning from groff (-ww: all warnings)
. tests/lib.sh
need groff
make --no-print-directory -s man/kinestat.1 >/dev/null 2>&1 || fail "make man/kinestat.1"
groff -man -ww -z man/kinestat.1 2> tests/out/man_render.warn
[ -s tests/out/man_render.warn ] && fail "groff warns: $(head -5 tests/out/man_render.warn)"
finish
