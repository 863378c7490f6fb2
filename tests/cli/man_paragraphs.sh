# The man page starts a new paragraph after every indented block: text
# right after .RE would run on in the block's paragraph (the roll_split
# table's was one) - each .RE is followed by a request (.PP, .SS, ...).
. tests/lib.sh
make --no-print-directory -s build/man/kinestat.1 >/dev/null 2>&1 || fail "make build/man/kinestat.1"
for f in man/kinestat.1.in build/man/kinestat.1; do
  bad=$(awk 'prev == ".RE" && $0 !~ /^\./ { print FILENAME ":" NR ": " $0 } { prev = $0 }' "$f")
  [ -z "$bad" ] || fail "text runs on after .RE: $bad"
done
finish
