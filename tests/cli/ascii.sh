# kinestat writes ASCII only, so that its tables, messages and text charts
# read the same in every locale: in the C locale of a bare container the
# dashboard (ncurses) shows a byte above 127 as ~@ escapes, and a pipe to
# another tool needs no decoding.  Every command's help, results (text and
# JSON), the explain walk-throughs, a text chart and the error messages are
# read under LC_ALL=C for a byte above 127; and no string of src/ spells a
# non-ASCII character as an escape.
. tests/lib.sh
need gnuplot
scratch ascii
export LC_ALL=C
# the help of every command
cmds=$($KS --help | awk '/^Commands/ { on = 1; next } on && /^  [a-z]/ { print $1 }' | sort -u)
[ "$(echo "$cmds" | wc -w)" -ge 25 ] || fail "only $(echo "$cmds" | wc -w) commands in --help: $cmds"
for c in $cmds; do set -- "$@" -e "help $c"; done
$KS -v $V "$@" -e 'help terms' > $T/help.txt 2>&1 || fail "help of every command: exit $?"
run() { $KS -v ${VEH:-$V} "$@" >> $T/out.txt 2>&1; $KS -v ${VEH:-$V} --json "$@" >> $T/out.txt 2>&1; }
run -e 'show hardpoints' -e 'show corners' -e 'show vehicle' -e 'analyze' -e 'corner 3 history' -e 'show result' \
  -e 'show iterations' -e 'show screw FL' -e 'geometry' -e 'compliance' -e 'baseline' -e 'set front.N3 dz=2' -e 'compare'
run -e 'explain analyze' -e 'explain corner 3' -e 'explain opt' -e 'sens roll top=5' -e 'travel FL -20 20 10' \
  -e 'steer curve -10 10 10' -e 'sweep ay 0 4 2' -e 'mc 20 seed=1' -e 'doe front.N3.z 650 670 10'
VEH=vehicles/macpherson.lua run -e 'geometry' -e 'corner 3'
VEH=vehicles/elastic_zhou2020.lua run -e 'corner 3' -e 'compliance'
run -e 'corner 3' -e 'plot roll to terminal size 80x24' -e 'plot geometry view=front to terminal size 80x24' -e 'plot gradient 0 4 2 to terminal size 80x24'
# messages: a mistyped command, a bad hardpoint, a bad vehicle file
run -e 'cornr 3'
run -e 'set front.N99 1 2 3'
run -e 'corner -x'
printf 'return { front = 3 }\n' > $T/bad.lua
VEH=$T/bad.lua run -e 'analyze'
grep -q 'did you mean' $T/out.txt || fail "the mistyped command's message is not among the output"
grep -q 'roll gradient\|converged after' $T/out.txt || fail "no cornering among the output: $(head -c 300 $T/out.txt)"
for f in $T/help.txt $T/out.txt; do
  [ "$(wc -c < $f)" -gt 5000 ] || fail "$f: only $(wc -c < $f) bytes"
  bad=$(grep -n -P '[^\x00-\x7F]' $f | head -3)
  [ -z "$bad" ] || fail "$(basename $f): a byte above 127 in: $bad"
done
# the sources spell no non-ASCII character in a string (\u, \U, octal or hex
# above 127; "\\u" is JSON's escape, written out; a comparison with input's
# bytes, the byte-order mark a vehicle file may start with, is no output)
esc=$(grep -n -P '(^|[^\\])(\\\\)*\\(u[0-9a-fA-F]{4}|U[0-9a-fA-F]{8}|x[89a-fA-F][0-9a-fA-F]|[23][0-7][0-7])' src/*/*.c src/*/*.h |
  grep -v 'memcmp(' | head -3)
[ -z "$esc" ] || fail "a non-ASCII character spelled in src: $esc"
finish
