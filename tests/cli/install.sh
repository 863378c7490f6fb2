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
expect_exit 0 sh scripts/install-deps
[ -z "$(out)$(err)" ] || fail "install-deps is not quiet when all is installed: $(out)$(err)"
# the man page's command list is the command table
for c in $(./kinestat --help | sed -n 's/^  \([a-z]*\) .*/\1/p'); do
  grep -q "^\.B $c" man/kinestat.1 || fail "command $c missing from the man page"
done
finish
