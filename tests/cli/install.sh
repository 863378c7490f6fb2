# make install honours PREFIX and DESTDIR; the dependency script is quiet
# and idempotent when everything is there
. tests/lib.sh
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
make --no-print-directory -s install PREFIX=/opt/ks DESTDIR="$d" >/dev/null 2>"$d/err" || fail "make install: $(cat "$d/err")"
[ -x "$d/opt/ks/bin/kinestat" ] || fail "no $d/opt/ks/bin/kinestat"
[ -f "$d/opt/ks/share/man/man1/kinestat.1" ] || fail "no man page under DESTDIR/PREFIX"
grep -q '^\.SH COMMANDS' "$d/opt/ks/share/man/man1/kinestat.1" || fail "installed man page has no COMMANDS"
"$d/opt/ks/bin/kinestat" --version | grep -q '^kinestat ' || fail "installed binary does not run"
# the installed binary carries its vehicle-file vocabulary
(cd "$d" && "$d/opt/ks/bin/kinestat" -v "$OLDPWD/$V" -e 'analyze' >/dev/null) || fail "installed binary cannot load a vehicle"
# the vehicles, scripts and lessons under PREFIX/share/kinestat, found by name from any
# directory (by the program beside them: PREFIX/bin/kinestat, DESTDIR or not)
for f in vehicles/zhou2020.lua vehicles/elastic_zhou2020.lua scripts/table4.lua scripts/table6.lua \
    scripts/lessons/lesson1_line_and_twist.lua; do
  [ -f "$d/opt/ks/share/kinestat/$f" ] || fail "no $f under DESTDIR/PREFIX/share/kinestat"
done
data="$d/opt/ks/share/kinestat"
(cd "$d" && "$d/opt/ks/bin/kinestat" zhou2020 -e 'show vehicle' > "$d/veh" 2>&1) ||
  fail "kinestat zhou2020 from another directory: $(cat "$d/veh")"
grep -q "^file  *$data/vehicles/zhou2020.lua$" "$d/veh" || fail "zhou2020 not found in the data: $(cat "$d/veh")"
(cd "$d" && "$d/opt/ks/bin/kinestat" -s table4.lua > "$d/t4" 2>&1) ||
  fail "kinestat -s table4.lua from another directory: $(cat "$d/t4")"
grep -q '^kinestat, four springs  *0\.08  *-47\.93  *900\.08  *3\.053' "$d/t4" || fail "table4.lua: $(head -3 "$d/t4")"
(cd "$d" && "$d/opt/ks/bin/kinestat" -s lesson4_cornering < /dev/null > "$d/l4" 2>&1) ||
  fail "a lesson by its name: $(cat "$d/l4")"
# the man page says where they are
grep -q '/opt/ks/share/kinestat/vehicles' "$d/opt/ks/share/man/man1/kinestat.1" || fail "the man page's FILES lacks the data"
expect_exit 0 sh scripts/install-deps
[ -z "$(out)$(err)" ] || fail "install-deps is not quiet when all is installed: $(out)$(err)"
# the man page's command list is the command table
for c in $(build/kinestat --help | sed -n 's/^  \([a-z]*\) .*/\1/p'); do
  grep -q "^\.B $c" build/man/kinestat.1 || fail "command $c missing from the man page"
done
finish
