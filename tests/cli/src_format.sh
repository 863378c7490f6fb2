# Every printf-like function of src/ (one that takes a const char *fmt)
# carries __attribute__((format(printf, N, M))) on its declaration, so that
# the compiler checks each call's format against its arguments.
. tests/lib.sh
T=$(mktemp -d /tmp/ks_fmt.XXXXXX)
trap 'rm -rf "$T"' EXIT
# the functions defined with a format parameter
sed -n 's/^[a-z][a-z_ ]*[ *]\([a-z_][a-z_0-9]*\)(.*const char \*fmt.*/\1/p' src/*/*.c | sort -u > "$T/defined"
[ "$(wc -l < "$T/defined")" -ge 5 ] || fail "only $(wc -l < "$T/defined") printf-like functions found: $(cat "$T/defined")"
# the functions declared with the attribute (on the line of the name or the next)
awk '!/^[ \t]*__attribute__/ { if (match($0, /[a-z_][a-z_0-9]*\(/)) name = substr($0, RSTART, RLENGTH - 1) }
     /__attribute__\(\(format\(printf, [0-9]+, [0-9]+\)\)\)/ { print name }' src/*/*.h src/*/*.c | sort -u > "$T/attributed"
for f in $(cat "$T/defined"); do
  grep -qx "$f" "$T/attributed" || fail "$f takes a format but has no format attribute"
done
finish
