#!/bin/sh
# tests/cli/man_pages.sh - the three man pages, by Debian's convention:
# kinestat(1) the program, kinestat-vehicle(5) the vehicle file and
# kinestat-lua(7) the Lua API.  Each builds under build/man/ (nothing in the
# tree), renders without a warning (groff -ww, man --warnings), has a NAME
# that lexgrog reads (what mandb and whatis index), names the other two in
# its SEE ALSO, and make install puts each in its section's folder
# (uninstall removes them).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need groff man lexgrog
scratch man_pages
pages="kinestat.1 kinestat-vehicle.5 kinestat-lua.7"
make --no-print-directory -s $(for p in $pages; do printf 'build/man/%s ' $p; done) >/dev/null 2>"$T/make.err" ||
  fail "make the man pages: $(head -c 300 "$T/make.err")"
for p in $pages; do
  [ -f "man/$p.in" ] || fail "no man/$p.in"
  [ ! -e "man/$p" ] || fail "man/$p is in the tree: the pages are built under build/man/"
  M=build/man/$p
  [ -s "$M" ] || { fail "no $M"; continue; }
  name=${p%.*} sec=${p##*.}
  th=$(head -n 1 "$M" | awk '{ print $1, $2, $3 }')
  [ "$th" = ".TH $(echo "$name" | tr 'a-z' 'A-Z') $sec" ] || fail "$p: its .TH is not '$name $sec': $(head -n 1 "$M")"
  groff -man -ww -z "$M" 2> "$T/groff.$p"
  [ -s "$T/groff.$p" ] && fail "groff warns on $p: $(head -5 "$T/groff.$p")"
  MANWIDTH=80 man --warnings -l "$M" > "$T/render.$p" 2> "$T/man.$p"
  [ -s "$T/man.$p" ] && fail "man warns on $p: $(head -5 "$T/man.$p")"
  [ "$(wc -l < "$T/render.$p")" -ge 20 ] || fail "$p renders to $(wc -l < "$T/render.$p") lines"
  lexgrog "$M" > "$T/whatis.$p" 2>&1 || fail "lexgrog cannot read the NAME of $p: $(cat "$T/whatis.$p")"
  grep -q "\"$name - " "$T/whatis.$p" || fail "$p: its NAME is not '$name - ...': $(cat "$T/whatis.$p")"
  for q in $pages; do
    [ "$q" = "$p" ] && continue
    qn=${q%.*} qs=${q##*.}
    sed -n '/^\.SH SEE ALSO$/,/^\.SH /p' "$M" | grep -q "^\.BR $(echo "$qn" | sed 's/-/\\\\-/') ($qs)" ||
      fail "$p: SEE ALSO does not name $qn($qs)"
  done
done
# (and the lint sees a warning: a page with an unknown request)
sed '2i .FOO' build/man/kinestat-lua.7 > "$T/bad.7"
groff -man -ww -z "$T/bad.7" 2> "$T/bad.warn"
[ -s "$T/bad.warn" ] || fail "groff -ww does not warn on an unknown request"
# make install and uninstall
d=$T/dest
make --no-print-directory -s install PREFIX=/opt/ks DESTDIR="$d" >/dev/null 2>"$T/install.err" ||
  fail "make install: $(head -c 300 "$T/install.err")"
for p in $pages; do
  f="$d/opt/ks/share/man/man${p##*.}/$p"
  [ -f "$f" ] || { fail "make install did not put $p in $f"; continue; }
  cmp -s "build/man/$p" "$f" || fail "the installed $p is not build/man/$p"
  MANWIDTH=80 man -l "$f" 2>/dev/null | grep -q '^SEE ALSO' || fail "the installed $p does not render"
done
grep -q "/opt/ks/share/kinestat/vehicles/zhou2020\.lua" "$d/opt/ks/share/man/man5/kinestat-vehicle.5" ||
  fail "kinestat-vehicle(5)'s FILES lacks the installed vehicles"
grep -q "/opt/ks/share/kinestat/scripts" "$d/opt/ks/share/man/man7/kinestat-lua.7" ||
  fail "kinestat-lua(7)'s FILES lacks the installed scripts"
make --no-print-directory -s uninstall PREFIX=/opt/ks DESTDIR="$d" >/dev/null 2>&1 || fail "make uninstall"
for p in $pages; do
  [ -e "$d/opt/ks/share/man/man${p##*.}/$p" ] && fail "make uninstall left $p"
done
# the installed pages name the data under PREFIX: build/man/ is the default's again
make --no-print-directory -s all >/dev/null 2>&1
finish
