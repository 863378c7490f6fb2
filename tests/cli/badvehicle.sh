# bad vehicle files: one message naming the file, line, corner and hardpoint
# (the line of the hardpoint when the file has it, else of the corner's constructor),
# exit status 1, never a crash or a NaN
. tests/lib.sh
# the lines of the front and rear constructors (and of N4) in the paper's vehicle
FL=$(grep -n 'front = double_wishbone' "$V" | cut -d: -f1); RL=$(grep -n 'rear = multilink' "$V" | cut -d: -f1)
N4=$(grep -n 'N4 = {1330' "$V" | cut -d: -f1)
# (under /tmp whatever TMPDIR says: the messages name the whole path only
# while it is shorter than Lua's chunk names)
d=$(mktemp -d /tmp/ks_badvehicle.XXXXXX); trap 'rm -rf "$d"' EXIT
# mk NAME SED-SCRIPT: a variant of the paper's vehicle
mk() { sed -e "$2" "$V" > "$d/$1.lua"; }
check() { # check NAME REGEX
  expect_exit 1 $KS -v "$d/$1.lua" -e 'analyze 3'
  expect_err_match "$2"
  err | grep -qiw 'nan' && fail "$1: NaN in the message"
  [ "$(err | wc -l)" = 1 ] || fail "$1: $(err | wc -l) lines of message"
  out | grep -q . && fail "$1: output on stdout"
}
mk syntax 's/N4 = {1330, 664.5, 687},/N4 = {1330, 664.5 687},/'
check syntax "^kinestat: $d/syntax.lua:$N4: '}' expected"
mk missing 's/ N52 = {1509, 420, 678},//'
check missing "$d/missing.lua:$FL: front corner FL: missing hardpoint N52 \(a double_wishbone\)"
mk unknown 's/N92 = {1334/N99 = {1334/'
check unknown "$d/unknown.lua:$(line_of $d/unknown.lua 'N99 ='): front corner FL: unknown hardpoint 'N99' \(a double_wishbone"
# a slip of a name or an alias gets the guess the commands give (N99 none: N91 or N92?)
mk slip 's/    N3 = {1401.5, 420, 672},/    N3 = {1401.5, 420, 672}, N33 = {1, 2, 3},/'
check slip "$d/slip.lua:$(line_of $d/slip.lua 'N33 ='): front corner FL: unknown hardpoint 'N33'; did you mean 'N3'\? \(a double_wishbone has "
mk slip2 's/N7 = {1185, 370, 332}/tie_rod_iner = {1185, 370, 332}/'
check slip2 "$d/slip2.lua:$(line_of $d/slip2.lua 'tie_rod_iner ='): front corner FL: unknown hardpoint 'tie_rod_iner'; did you mean 'tie_rod_inner'\? "
mk nonnum 's/N3 = {1401.5, 420, 672}/N3 = {1401.5, "420", 672}/'
check nonnum "$d/nonnum.lua:$(line_of $d/nonnum.lua ' N3 ='): front corner FL: N3: coordinate y is string, not a number"
mk notfinite 's/N8 = {1359.5, 736.7, 202}/N8 = {1359.5, 0\/0, 202}/'
check notfinite "$d/notfinite.lua:$(line_of $d/notfinite.lua ' N8 ='): front corner FL: N8: coordinate y is not a finite number"
mk coincident 's/N52 = {1509, 420, 678}/N52 = {1294, 420, 666}/'
check coincident "$d/coincident.lua:$(line_of $d/coincident.lua ' N51 ='): front corner FL: joints N51 and N52 coincide"
# rank 4: the rear links N6-N7 and N4-N5 on one line
mk rank 's/N7 = {-1255, 496, 682.9}/N7 = {-1492, 465, 682.9}/'
check rank "$d/rank.lua:$RL: rear corner RL: singular linkage: the constraint wrenches have rank 4, not 5: the wheel has 2 degrees of freedom, not 1 \(dependent lines: N4-N5, N6-N7\)"
mk strut 's/N3 = {-1492, 465, 782.9}/N3 = {-1256.2, 796.6, 210.9}/'
check strut "$d/strut.lua:$(line_of $d/strut.lua 'N1 = [{]-1256'): rear corner RL: joints N1 and N3 coincide: the strut has zero length"
# a hardpoint written by its alias is found by it; a corner made of a
# table built before names the line of its call (no table opens there); a
# file's own error() keeps the line it gives
mk alias 's/N6 = {1220, 702.5, 336.8}/tie_rod_outer = {1220, 702.5, 1e9}/'
check alias "$d/alias.lua:$(line_of $d/alias.lua 'tie_rod_outer ='): front corner FL: N6: coordinate z = 1e\+09 mm is out of range"
sed -n '/^  front = double_wishbone {$/,/^  },$/p' "$V" | sed -e '1s/.*/local F = {/' -e '$s/.*/}/' -e 's/N8 = {1359.5, 736.7, 202}/N8 = {1359.5, 736.7, "x"}/' > "$d/F.lua"
{ cat "$d/F.lua"; sed -e 's/^  front = double_wishbone {$/  front = double_wishbone(F),/' "$V" | awk '/^  front = double_wishbone\(F\),$/ { print; skip = 1; next } skip && /^  },$/ { skip = 0; next } !skip'; } > "$d/var.lua"
check var "$d/var.lua:$(line_of $d/var.lua 'double_wishbone[(]F[)]'): front corner FL: N8: coordinate z is string, not a number"
# a path longer than Lua's 60 characters of a chunk name ("...", its end),
# with a colon and digits in it: the line moved is the message's, not the path's
long="$d/$(printf '%040d' 0)/run:1: $(printf '%010d' 0)"
mkdir -p "$long" && cp "$d/nonnum.lua" "$long/b.lua"
expect_exit 1 $KS -v "$long/b.lua" -e 'analyze 3'
expect_err_match "^kinestat: \.\.\.0+/run:1: 0+/b\.lua:$(line_of $d/nonnum.lua ' N3 ='): front corner FL: N3: coordinate y is string"
# and a syntax error there names the file once, as Lua shortens it
cp "$d/syntax.lua" "$long/s.lua"
expect_exit 1 $KS -v "$long/s.lua" -e 'analyze 3'
expect_err_match "^kinestat: \.\.\.0+/run:1: 0+/s\.lua:$N4: '}' expected"
[ "$(grep -o 's\.lua' /tmp/ks_err.$$ | wc -l)" = 1 ] || fail "a syntax error under a long path names the file twice: $(err)"
printf 'error("check: spring is not set")\nreturn vehicle { spring = 30 }\n' > "$d/own.lua"
check own "^kinestat: $d/own.lua:1: check: spring is not set$"
# a file's message that starts with "..." is no shortened path: the file is named
printf 'error("...no spring", 0)\nreturn vehicle { spring = 30 }\n' > "$d/dots.lua"
check dots "^kinestat: $d/dots.lua: \.\.\.no spring$"
# an explicit right corner that is broken is named as such
sed -e 's/^}$/  FR = double_wishbone { contact = {1360, -770, 0}, spring = 30, N1 = {1340, -650, 205}, N3 = {1401.5, -420, 672}, N4 = {1330, -664.5, 687}, N51 = {1294, -420, 666}, N52 = {1294, -420, 666}, N6 = {1220, -702.5, 336.8}, N7 = {1185, -370, 332}, N8 = {1359.5, -736.7, 202}, N91 = {1007, -367.5, 219}, N92 = {1334, -353.5, 212} },\n}/' "$V" > "$d/fr.lua"
check fr "$d/fr.lua:[0-9]+: front corner FR: joints N51 and N52 coincide"
expect_exit 1 $KS -v "$d/none.lua" -e 'analyze'
expect_err_match "$d/none.lua: cannot open the vehicle file"
printf 'return 42\n' > "$d/num.lua"
check num "the file must end with 'return vehicle"
mk huge 's/N8 = {1359.5, 736.7, 202}/N8 = {1359.5, 1e160, 202}/'
check huge "$d/huge.lua:$(line_of $d/huge.lua ' N8 ='): front corner FL: N8: coordinate y = 1e\+160 mm is out of range"
# a field of `return vehicle {...}` (a tail call, of which Lua knows no
# line) is named at its own line, found in the file's one vehicle table;
# an error of no field still names the file
sed -e 's/mass = 1000,/mass = 0,/' "$V" > "$d/mass0.lua"
check mass0 "^kinestat: $d/mass0.lua:$(line_of "$d/mass0.lua" 'mass = 0'): vehicle: mass must be a number > 0 \(kg\)"
sed -e 's/mass = 1000,//' "$V" > "$d/nomass.lua"
check nomass "^kinestat: $d/nomass.lua: vehicle: missing mass$"
# (a line only where it is sure: not when two vehicle tables give the
# field, nor in a file that makes more than a few)
{ echo 'local function other() return vehicle { mass = 1 } end'; cat "$d/mass0.lua"; } > "$d/two.lua"
check two "^kinestat: $d/two.lua: vehicle: mass must be a number > 0 \(kg\)$"
{ i=0; while [ $i -lt 20 ]; do echo "local function f$i() return vehicle { name = 'x' } end"; i=$((i + 1)); done
  cat "$d/mass0.lua"; } > "$d/many.lua"
check many "^kinestat: $d/many.lua: vehicle: mass must be a number > 0 \(kg\)$"
{ i=0; while [ $i -lt 3 ]; do echo "local function f$i() return vehicle { name = 'x' } end"; i=$((i + 1)); done
  cat "$d/mass0.lua"; } > "$d/few.lua"
check few "^kinestat: $d/few.lua:$(line_of "$d/few.lua" 'mass = 0'): vehicle: mass must be a number > 0 \(kg\)$"
printf 'while true do end\n' > "$d/loop.lua"
check loop "^kinestat: $d/loop.lua: the vehicle file runs too long"
printf 'local t = {} for i = 1, 1e9 do t[i] = {} end\n' > "$d/mem.lua"
check mem "^kinestat: $d/mem.lua: the vehicle file uses too much memory"
# what the file does to vehicle{}'s result afterwards cannot change the
# checked vehicle (nor crash the reader)
sed -e 's/^return vehicle {/local v = vehicle {/' "$V" > "$d/mutate.lua"
printf 'v.front = nil\nv.rear = {points = 5}\nreturn v\n' >> "$d/mutate.lua"
expect_exit 0 $KS -v "$d/mutate.lua" --json -e 'analyze 3'
out | grep -q '"FL":{[^}]*"K":22.187' || fail "mutated token changed the vehicle"
# a failed load in a session leaves the model as it was
expect_exit 0 $KS -v $V --json -e "show vehicle"
before=$(out)
printf 'load %s\nshow vehicle\n' "$d/notfinite.lua" | $KS --plain --json -v $V > "$d/after.out" 2>"$d/after.err"
[ "$(tail -n 1 "$d/after.out")" = "$before" ] || fail "a failed load changed the model"
grep -q "notfinite.lua:$(line_of $d/notfinite.lua ' N8 =')" "$d/after.err" || fail "failed load in a session: $(cat "$d/after.err")"
finish
