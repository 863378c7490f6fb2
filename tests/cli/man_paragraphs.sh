# The man page starts a new paragraph after every indented block: text
# right after .RE would run on in the block's paragraph (the roll_split
# table's was one) - each .RE is followed by a request (.PP, .SS, ...).
. tests/lib.sh
make --no-print-directory -s build/man/kinestat.1 build/man/kinestat-vehicle.5 build/man/kinestat-lua.7 >/dev/null 2>&1 || fail "make the man pages"
for f in man/kinestat.1.in man/kinestat-vehicle.5.in man/kinestat-lua.7.in build/man/kinestat.1 build/man/kinestat-vehicle.5 build/man/kinestat-lua.7; do
  bad=$(awk 'prev == ".RE" && $0 !~ /^\./ { print FILENAME ":" NR ": " $0 } { prev = $0 }' "$f")
  [ -z "$bad" ] || fail "text runs on after .RE: $bad"
done
finish
