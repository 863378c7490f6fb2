# save into a vehicle file written by hand: an anti-roll bar, tyre rates and
# bushings added by set are written into the axle's table, in the file's own
# indentation, and nothing else of the file changes (diff: the new lines
# only); taken away again, the file is the original to the byte.  The
# figures, from a file written independently: the paper's vehicle given the
# front bar, the 150 N/mm tyres and the bushings of
# vehicles/elastic_zhou2020.lua, saved into a copy of vehicles/zhou2020.lua
# and loaded again, gives that file's `corner 3` and `compliance` to the
# last digit of the JSON (the roll stiffness split among them, front share
# 75.41268686664095 %).  A layout that save cannot write into (an axle's
# table held by a local variable, made by a function or in a loop) is
# refused, naming the file and the line, and the file stays as it was.
# One corner set apart from its axle (a tyre rate, a bushing, a spring on
# FR or RL alone) is written as the file's format gives such a corner, a
# right corner of its own (FR = TYPE { ... }, its points the mirror of the
# axle's) after the axle's table; loaded again it gives the figures of
# before the save (analyze's tyres, compliance's column of that corner, the
# others as the original's) and those of the vehicle saved anew; set back
# or undone, the file is the original to the byte.  A table whose last
# entry has no ',' keeps its last entry without one: nothing is added that
# stays behind.
. tests/lib.sh
scratch save_parts
E=vehicles/elastic_zhou2020.lua
BAR='pivot 1200 560 230 arm 1380 560 240 link 1380 600 400 rate 20'
# only_added ORIG NEW: NEW is ORIG with lines added, none changed or taken out
only_added() { diff "$1" "$2" > $T/diff; [ $? -le 1 ] && ! grep -q '^[<-]' $T/diff || fail "$2 is not $1 with lines added: $(head -c 400 $T/diff)"; }
added() { grep '^>' $T/diff | sed 's/^> //'; }
split() { grep -E '^(  roll stiffness|  share of the total|  anti-roll bar|front share|roll  )' $T/fig; }
# save_keeps FILE WHAT FORCE SET...: the sets, then `save FILE FORCE`; FILE
# loaded again gives corner 3's roll and roll stiffness split as printed before
save_keeps() { f=$1; what=$2; force=$3; shift 3
  n=$#; for c; do set -- "$@" -e "$c"; done; shift $n
  expect_exit 0 $KS -v $f "$@" -e 'corner 3' -e "save $f$force"
  out > $T/fig; before=$(split)
  expect_exit 0 $KS -v $f -e 'corner 3'; out > $T/fig
  [ "$(split)" = "$before" ] || fail "$what: corner 3 after the save: $(split), before: $before"; }

# ---- the paper's vehicle given the elastic file's parts ----
cp $V $T/z.lua
ino=$(stat -c %i $T/z.lua)
expect_exit 0 $KS -v $T/z.lua -e "set front.antiroll_bar $BAR" -e 'set front.tyre_rate 150' \
  -e 'set rear.tyre_rate 150' -e 'set front.bushing 5000' -e 'set rear.bushing 5000' -e 'set rear.bushings.N9 8000' \
  -e 'corner 3' -e "save $T/z.lua"
out > $T/fig
before=$(split)
[ -n "$before" ] || fail "corner 3 printed no roll stiffness split"
expect_out_match '^numbers rewritten in place \(comments kept\) +0$'
expect_out_match '^parts written in or taken out +5$'
only_added $V $T/z.lua
# (a new file renamed into place, no leftover beside it)
[ "$(stat -c %i $T/z.lua)" != "$ino" ] || fail "the file was written over, not replaced by a new one"
ls -A $T | grep -q '^z\.lua\..' && fail "a temporary file was left: $(ls -A $T)"
cat > $T/want <<'EOF'
    antiroll_bar = {
      pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400},
      rate = 20,
    },
    tyre_rate = 150,
    bushing = 5000,
    tyre_rate = 150,
    bushings = { N5 = 5000, N7 = 5000, N9 = 8000, N11 = 5000, N13 = 5000 },
EOF
added > $T/got
cmp -s $T/want $T/got || fail "the lines written in: $(cat $T/got)"
# (before each axle's strut_box: the front's after its lower arm pivots)
grep -q '^28a29,34$' $T/diff && grep -q '^44a51,52$' $T/diff || fail "written in elsewhere: $(grep '^[0-9]' $T/diff)"
# loaded again: the split printed before the save, and the elastic file's figures to the bit
expect_exit 0 $KS -v $T/z.lua -e 'corner 3'
out > $T/fig
[ "$(split)" = "$before" ] || fail "corner 3 after the save: $(split), before: $before"
expect_out_match '^front share +75\.4127 +%$'
expect_exit 0 $KS -v $T/z.lua --json -e 'corner 3' -e 'compliance'
out > $T/saved.json
expect_exit 0 $KS -v $E --json -e 'corner 3' -e 'compliance'
out > $T/elastic.json
cmp -s $T/saved.json $T/elastic.json || fail "the saved file does not give vehicles/elastic_zhou2020.lua's figures"
grep -q '"front_share_pct":75.41268686664095' $T/saved.json || fail "front share: $(grep -o '"front_share_pct":[0-9.]*' $T/saved.json)"
# taken away again: the original file to the byte
expect_exit 0 $KS -v $T/z.lua -e 'set front.antiroll_bar none' -e 'set front.tyre_rate none' \
  -e 'set rear.tyre_rate none' -e 'set front.bushing none' -e 'set rear.bushing none' -e "save $T/z.lua"
expect_out_match '^parts written in or taken out +5$'
cmp -s $V $T/z.lua || fail "the parts taken away did not give back the original: $(diff $V $T/z.lua | head -c 300)"

# ---- two other vehicles: a MacPherson front (a strut_box with comment lines
# above it) and semi-trailing arms (a front table without strut_box) ----
for car in macpherson semi_trailing fs_pushrod; do
  cp vehicles/$car.lua $T/$car.lua
  save_keeps $T/$car.lua $car '' "set front.antiroll_bar $BAR" 'set rear.tyre_rate 180' 'set front.bushing 4000'
  only_added vehicles/$car.lua $T/$car.lua
  [ "$(grep -c "^>" $T/diff)" = 6 ] || fail "$car: $(grep -c "^>" $T/diff) lines written in, want 6"
  added | grep -q '^    antiroll_bar = {$' && added | grep -q '^    tyre_rate = 180,$' &&
    added | grep -q '^    bushing = 4000,$' || fail "$car: the lines written in: $(added)"
  expect_exit 0 $KS -v $T/$car.lua -e 'set front.antiroll_bar none' -e 'set rear.tyre_rate none' \
    -e 'set front.bushing none' -e "save $T/$car.lua"
  cmp -s vehicles/$car.lua $T/$car.lua || fail "$car: not the original again: $(diff vehicles/$car.lua $T/$car.lua | head -c 300)"
done
# the MacPherson's bar goes above the comment lines of its strut_box
cp vehicles/macpherson.lua $T/mac.lua
expect_exit 0 $KS -v $T/mac.lua -e "set front.antiroll_bar $BAR" -e "save $T/mac.lua"
grep -A6 'N91 = {1007, 367.5, 219}' $T/mac.lua | sed -n 2p | grep -q '^    antiroll_bar = {$' ||
  fail "macpherson: the bar is not after the lower arm pivots: $(grep -A6 'N91 = ' $T/mac.lua | head -3)"

# the file's own style: numbers written { x, y, z }, tables indented by tabs
sed -E 's/\{(-?[0-9][^{}]*)\}/{ \1 }/g' vehicles/semi_trailing.lua > $T/spaced.lua
sed -E 's/^      /\t\t\t/; s/^    /\t\t/; s/^  /\t/' $V > $T/tabs.lua
for f in spaced tabs; do
  cp $T/$f.lua $T/${f}0.lua
  expect_exit 0 $KS -v $T/$f.lua -e "set front.antiroll_bar $BAR" -e "save $T/$f.lua"
  only_added $T/${f}0.lua $T/$f.lua
  added > $T/got
done
printf '\t\tantiroll_bar = {\n\t\t\tpivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400},\n\t\t\trate = 20,\n\t\t},\n' > $T/want
cmp -s $T/want $T/got || fail "tabs: $(cat -A $T/got)"
diff $T/spaced0.lua $T/spaced.lua | grep -q '^>       pivot = { 1200, 560, 230 }, arm = { 1380, 560, 240 }, link = { 1380, 600, 400 },$' ||
  fail "spaced: $(diff $T/spaced0.lua $T/spaced.lua)"

# ---- taken out of the elastic file: the bar with the comment lines above it,
# the tyre rate and bushing with their comments, the rear bushings ----
cp $E $T/e.lua
expect_exit 0 $KS -v $T/e.lua -e 'set front.antiroll_bar none' -e 'set front.tyre_rate none' \
  -e 'set front.bushing none' -e 'set rear.bushing none' -e "save $T/e.lua"
diff $E $T/e.lua > $T/diff
grep -q '^[>]' $T/diff && fail "lines written in: $(grep '^>' $T/diff)"
[ "$(grep -c '^<' $T/diff)" = 13 ] || fail "$(grep -c '^<' $T/diff) lines taken out, want 13: $(cat $T/diff)"
grep -q 'the bar: pivot on its axis' $T/e.lua && fail "the bar's comment lines stayed"
grep -q 'the toe link N8-N9' $T/e.lua && fail "the rear bushings' comment lines stayed"
grep -q 'tyres of 150 N/mm vertical rate' $T/e.lua || fail "the file's head comment was taken out"
grep -q '^    tyre_rate = 150,$' $T/e.lua || fail "the rear tyre rate was taken out"
# what is left loads to the paper's vehicle with rigid front tyres
expect_exit 0 $KS -v $T/e.lua --json -e 'analyze'
expect_out_match '"antiroll_bars":"front none, rear none"|"bar_Nm_per_deg":0'
# one rate for all become link by link: the entry rewritten whole, its comment kept
cp $E $T/e2.lua
expect_exit 0 $KS -v $T/e2.lua -e 'set front.bushings.N7 8000' -e "save $T/e2.lua"
diff $E $T/e2.lua > $T/diff
grep -q '^>     bushings = { N51 = 5000, N52 = 5000, N91 = 5000, N92 = 5000, N7 = 8000 }, *-- N/mm along N4-N51' $T/diff ||
  fail "the bushings not rewritten in place: $(cat $T/diff)"
[ "$(grep -c '^[<>]' $T/diff)" = 2 ] || fail "more than the bushing line changed: $(cat $T/diff)"
# a bar on a rocker replaced by one on the carrier: the bar's entry written anew in its place
cp tests/data/zhou2020_rockers.lua $T/rk.lua
save_keeps $T/rk.lua rockers '' "set front.antiroll_bar $BAR"
grep -q 'link_on = "rocker"' $T/rk.lua && fail "rockers: the old bar stayed"

# ---- undo after set, then save: the file as it was ----
cp $V $T/u.lua
expect_exit 0 $KS -v $T/u.lua -e "set front.antiroll_bar $BAR" -e 'set rear.tyre_rate 150' -e 'undo' -e 'undo' \
  -e "save $T/u.lua"
expect_out_match '^parts written in or taken out +0$'
cmp -s $V $T/u.lua || fail "undone, saved: the file changed"
cp $E $T/u2.lua
expect_exit 0 $KS -v $T/u2.lua -e 'set front.antiroll_bar none' -e 'undo' -e 'set rear.tyre_rate none' -e 'undo' \
  -e 'set front.bushing none' -e 'undo' -e 'redo' -e "save $T/u2.lua"
diff $E $T/u2.lua > $T/diff
[ "$(grep -c '^<' $T/diff)" = 1 ] && grep -q '^<     bushing = 5000, ' $T/diff && ! grep -q '^>' $T/diff ||
  fail "after undo and redo: $(cat $T/diff)"

# ---- an axle's table written on one line: the entry after its last ----
cat > $T/inline.lua <<'EOF'
-- the paper's vehicle, each axle's table written inline
return vehicle {
  name = "inline", mass = 1000, cg = {0, 0, 900},
  front = double_wishbone { contact = {1360, 770, 0}, spring = 30, spring_on = "carrier",
    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672}, N4 = {1330, 664.5, 687}, N51 = {1294, 420, 666},
    N52 = {1509, 420, 678}, N6 = {1220, 702.5, 336.8}, N7 = {1185, 370, 332}, N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212} },
  rear = multilink { contact = {-1340, 760, 0}, spring = 30, N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9}, N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9}, N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9}, N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9}, N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9}, N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9}, },
}
EOF
cp $T/inline.lua $T/inline0.lua
save_keeps $T/inline.lua inline '' "set front.antiroll_bar $BAR" 'set front.tyre_rate 120' 'set rear.tyre_rate 100'
grep -q 'N92 = {1334, 353.5, 212}, antiroll_bar = { pivot = {1200, 560, 230}, arm = {1380, 560, 240}, link = {1380, 600, 400}, rate = 20 }, tyre_rate = 120 },$' $T/inline.lua ||
  fail "inline front: $(grep 'N92' $T/inline.lua)"
grep -q 'N13 = {-1031.5, 552, 287.9}, tyre_rate = 100, },$' $T/inline.lua || fail "inline rear: $(grep 'N13' $T/inline.lua)"
expect_exit 0 $KS -v $T/inline.lua -e 'set front.antiroll_bar none' -e 'set front.tyre_rate none' \
  -e 'set rear.tyre_rate none' -e "save $T/inline.lua"
cmp -s $T/inline0.lua $T/inline.lua || fail "inline: not the original again: $(diff $T/inline0.lua $T/inline.lua)"

# ---- layouts save cannot write into: refused, naming the file and the line ----
# the front axle's table held by a local variable
{ sed -n '1,4p' $V
  echo 'local front = double_wishbone {'
  sed -n '/^  front = double_wishbone {$/,/^  },$/p' $V | sed '1d;$d' | sed 's/^  //'
  echo '}'
  sed -n '/^return vehicle {$/,/^  -- front: /p' $V | sed '$d'
  echo '  front = front, -- the table above'
  echo
  sed -n '/^  -- rear: /,$p' $V; } > $T/local.lua
cp $T/local.lua $T/local0.lua
line=$(line_of $T/local.lua '^  front = front,')
expect_exit 0 $KS -v $T/local.lua -e 'corner 3'
expect_exit 1 $KS -v $T/local.lua -e "set front.antiroll_bar $BAR" -e "save $T/local.lua"
expect_err_match "^kinestat: save: $T/local\.lua is a vehicle file written by hand .*: FL's anti-roll bar added has no place in the file: line $line gives front as an expression \(a local variable's table, or one a function or a loop builds\), not as a table written in place; save $T/local\.lua force rewrites it"
cmp -s $T/local0.lua $T/local.lua || fail "the refused save changed the file"
# (the rear, written in place in the same file, takes its parts)
expect_exit 0 $KS -v $T/local.lua -e 'set rear.tyre_rate 100' -e "save $T/local.lua"
only_added $T/local0.lua $T/local.lua
[ "$(added)" = '    tyre_rate = 100,' ] || fail "local: $(added)"
# the front axle made by a function
cat > $T/fn.lua <<'EOF'
-- the paper's vehicle, its front made by a function
local function axle(kind, x, t)
  t.contact = {x, 770, 0}
  t.spring = 30
  return kind(t)
end
return vehicle {
  name = "made by a function", mass = 1000, cg = {0, 0, 900},
  front = axle(double_wishbone, 1360, {
    spring_on = "carrier",
    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672}, N4 = {1330, 664.5, 687},
    N51 = {1294, 420, 666}, N52 = {1509, 420, 678}, N6 = {1220, 702.5, 336.8}, N7 = {1185, 370, 332},
    N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},
  }),
  rear = multilink {
    contact = {-1340, 760, 0}, spring = 30,
    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9}, N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9}, N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9}, N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},
  },
}
EOF
cp $T/fn.lua $T/fn0.lua
expect_exit 1 $KS -v $T/fn.lua -e 'set front.tyre_rate 100' -e "save $T/fn.lua"
expect_err_match "FL's tyre rate added has no place in the file: line 9 gives front as an expression"
cmp -s $T/fn0.lua $T/fn.lua || fail "the refused save changed the file"
# the axles' tables made in a loop
cat > $T/loop.lua <<'EOF'
-- the paper's vehicle, its axles made in a loop
local axles = {
  front = { double_wishbone, {1360, 770, 0}, { spring_on = "carrier",
    N1 = {1340, 650, 205}, N3 = {1401.5, 420, 672}, N4 = {1330, 664.5, 687},
    N51 = {1294, 420, 666}, N52 = {1509, 420, 678}, N6 = {1220, 702.5, 336.8}, N7 = {1185, 370, 332},
    N8 = {1359.5, 736.7, 202}, N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212} } },
  rear = { multilink, {-1340, 760, 0}, {
    N1 = {-1256.2, 796.6, 210.9}, N3 = {-1492, 465, 782.9}, N4 = {-1360, 680, 690.9}, N5 = {-1492, 465, 682.9},
    N6 = {-1360, 680, 690.9}, N7 = {-1255, 496, 682.9}, N8 = {-1493, 726, 233.9}, N9 = {-1495, 250, 264.9},
    N10 = {-1351, 720, 187.9}, N11 = {-1351, 270, 222.9}, N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9} } },
}
local v = { name = "made in a loop", mass = 1000, cg = {0, 0, 900} }
for name, a in pairs(axles) do
  a[3].contact, a[3].spring = a[2], 30
  v[name] = a[1](a[3])
end
return vehicle(v)
EOF
cp $T/loop.lua $T/loop0.lua
expect_exit 0 $KS -v $T/loop.lua -e 'corner 3'
expect_exit 1 $KS -v $T/loop.lua -e 'set rear.bushing 5000' -e "save $T/loop.lua"
expect_err_match "RL's bushings added has no place in the file: it writes no rear = TYPE \{ \.\.\. \} in its vehicle table"
cmp -s $T/loop0.lua $T/loop.lua || fail "the refused save changed the file"
# force writes it anew, and it loads to the model
save_keeps $T/loop.lua forced ' force' 'set rear.bushing 5000'

# ---- one corner set apart from its axle: the right corner written in as a
# corner of its own (FR = TYPE { ... }, the file's way of giving a corner
# that does not mirror the left), taken out when it mirrors the left again ----
# col FILE ROW N: the N-th figure of the table row ROW (a corner's column)
col() { grep -m1 "^  $2 " "$1" | sed "s/^  $2 *//" | awk -v n=$3 '{ print $n }'; }
# one_corner FILE WHAT FIG SET UNSET: FILE given SET, its FIG (a command with
# --json) printed, saved in place: lines written in only; loaded again, FIG
# as before the save and as the same vehicle saved anew (save's own writer)
# gives it; UNSET and saved again: the original to the byte, as SET saved,
# undone and saved again in one session
one_corner() { f=$1 what=$2 fig=$3 set=$4 unset=$5
  cp $f $T/orig.lua
  expect_exit 0 $KS -v $f --json -e "$set" -e "$fig" -e "save $T/anew.lua" -e "save $f"
  out | sed -n 2p > $T/before.json
  only_added $T/orig.lua $f
  expect_exit 0 $KS -v $f --json -e "$fig"; out > $T/after.json
  expect_exit 0 $KS -v $T/anew.lua --json -e "$fig"; out > $T/anew.json
  cmp -s $T/before.json $T/after.json || fail "$what: $fig after the save: $(cat $T/after.json | head -c 300)"
  cmp -s $T/anew.json $T/after.json || fail "$what: $fig not as the vehicle saved anew gives it"
  expect_exit 0 $KS -v $f -e "$unset" -e "save $f"
  cmp -s $T/orig.lua $f || fail "$what: set back, not the original again: $(diff $T/orig.lua $f | head -c 300)"
  cp $T/orig.lua $T/undo.lua
  expect_exit 0 $KS -v $T/undo.lua -e "$set" -e "save $T/undo.lua" -e 'undo' -e "save $T/undo.lua"
  cmp -s $T/orig.lua $T/undo.lua || fail "$what: undone: not the original again: $(diff $T/orig.lua $T/undo.lua | head -c 300)"; }

# the paper's vehicle, one front tyre of 200 N/mm (FR): the front's table stays,
# FR's own table goes after it, its points the mirror of the front's
cp $V $T/c.lua
expect_exit 0 $KS -v $T/c.lua -e 'set FR.tyre_rate 200' -e 'analyze'
out | sed 1,2d > $T/fig
expect_out_match '^tyres +FL rigid, FR 200, RL rigid, RR rigid N/mm$'
expect_exit 0 $KS -v $T/c.lua -e 'set FR.tyre_rate 200' -e "save $T/c.lua"
expect_out_match '^parts written in or taken out +1$'
only_added $V $T/c.lua
grep -q '^33a34,50$' $T/diff || fail "FR written in elsewhere than after the front's table: $(grep '^[0-9]' $T/diff)"
added > $T/got
[ "$(sed -n '1p;2p;3p;16p;17p' $T/got)" = "$(printf '%s\n' '  FR = double_wishbone {' '    spring = 30,' \
  '    contact = {1360, -770, 0},' '    tyre_rate = 200,' '  },')" ] || fail "FR's table: $(cat $T/got)"
# (each point of FR's the mirror of the front's, as the file writes it)
for pt in N1 N3 N4 N51 N52 N6 N7 N8 N91 N92 wheel_center spindle; do
  l=$(grep -o "$pt = {[^}]*}" $V | head -1 | awk -F'[{},]' '{ printf "%s{%s,%s,%s}", $1, $2, ($3 ~ /^ *-/ ? $3 : " -" substr($3, 2)), $4 }')
  grep -q "^    $l,$" $T/got || fail "FR.$pt: not the mirror of the front's ($l): $(grep "$pt =" $T/got)"
done
expect_exit 0 $KS -v $T/c.lua -e 'analyze'
out > $T/fig2
cmp -s $T/fig $T/fig2 || fail "analyze after the save: $(diff $T/fig $T/fig2 | head -c 300)"
# the other corners as in the original: the wheel rates, the tyre compression at rest
expect_exit 0 $KS -v $V -e 'set FR.tyre_rate 200' -e 'undo' -e 'analyze'
out > $T/fig0
grep '^  K  wheel rate' $T/fig0 > $T/want; grep '^  K  wheel rate' $T/fig2 > $T/got
cmp -s $T/want $T/got || fail "the wheel rates changed: $(cat $T/got)"
[ "$(col $T/fig2 'tyre compression' 1)" = rigid ] && [ "$(col $T/fig2 'tyre compression' 3)" = rigid ] &&
  [ "$(col $T/fig2 'tyre compression' 4)" = rigid ] && [ "$(col $T/fig2 'tyre compression' 2)" = 0.0000 ] ||
  fail "tyre compression: $(grep 'tyre compression' $T/fig2)"
# undone in the workbench, saved: FR mirrors the front again, its table taken out
expect_exit 0 $KS -v $T/c.lua -e 'set FR.tyre_rate none' -e "save $T/c.lua"
expect_out_match '^parts written in or taken out +1$'
cmp -s $V $T/c.lua || fail "FR's tyre taken away: not the original again: $(diff $V $T/c.lua | head -c 300)"
# set and undone in one session, saved each time: RR's table written in, then taken out
cp $V $T/c.lua
expect_exit 0 $KS -v $T/c.lua -e 'set RR.tyre_rate 180' -e "save $T/c.lua" -e 'show hardpoints' -e 'undo' \
  -e "save $T/c.lua"
[ "$(out | grep -c '^parts written in or taken out  *1$')" = 2 ] || fail "RR set and undone: $(out | head -c 300)"
cmp -s $V $T/c.lua || fail "RR set and undone: not the original again: $(diff $V $T/c.lua | head -c 300)"

# the left corner set alone: its number in the axle's table, the right one
# (as the file had it) a table of its own
one_corner $T/c.lua 'FL tyre' analyze 'set FL.tyre_rate 200' 'set FL.tyre_rate none'
expect_exit 0 $KS -v $T/c.lua -e 'set FL.tyre_rate 200' -e "save $T/c.lua"
only_added $V $T/c.lua
[ "$(added | head -1)" = '    tyre_rate = 200,' ] && added | grep -q '^  FR = double_wishbone {$' &&
  [ "$(added | grep -c tyre_rate)" = 1 ] || fail "FL tyre: $(added)"
cp $V $T/c.lua
# the elastic file, a worn bushing on one front corner (FR 3000 N/mm, FL's
# 5000 as before): compliance's FR column changes, the others stay as the file's
cp $E $T/ce.lua
one_corner $T/ce.lua 'FR bushing' compliance 'set FR.bushing 3000' 'set FR.bushing 5000'
expect_exit 0 $KS -v $T/ce.lua -e 'set FR.bushing 3000' -e 'compliance'
out | sed 1,2d > $T/fig
expect_exit 0 $KS -v $T/ce.lua -e 'set FR.bushing 3000' -e "save $T/ce.lua"
expect_exit 0 $KS -v $E -e 'compliance'
out > $T/fig0
for row in 'toe (+ in)' 'camber (+ out)' 'lateral (+ in)'; do
  for k in 1 3 4; do
    [ "$(col $T/fig "$row" $k)" = "$(col $T/fig0 "$row" $k)" ] || fail "compliance $row, corner $k changed"
  done
  [ "$(col $T/fig "$row" 2)" != "$(col $T/fig0 "$row" 2)" ] || fail "compliance $row: FR's bushing made no change"
done
expect_exit 0 $KS -v $T/ce.lua -e 'compliance'
out > $T/fig2
cmp -s $T/fig $T/fig2 || fail "compliance after the save: $(diff $T/fig $T/fig2 | head -c 300)"
only_added $E $T/ce.lua
grep -q '^  FR = double_wishbone {$' $T/ce.lua && added | grep -q '^    bushing = 3000,$' &&
  [ "$(added | grep -c 'bushing')" = 1 ] || fail "FR's table: $(added)"
# a MacPherson front and a spring switched off on one corner; semi-trailing
# arms in the file's own style (tabs, { x, y, z })
cp vehicles/macpherson.lua $T/cm.lua
one_corner $T/cm.lua 'macpherson FR tyre' analyze 'set FR.tyre_rate 220' 'set FR.tyre_rate none'
one_corner $T/cm.lua 'macpherson RR spring' 'corner 3' 'spring RR off' 'spring RR on'
sed -E 's/\{(-?[0-9][^{}]*)\}/{ \1 }/g' vehicles/semi_trailing.lua | sed -E 's/^      /\t\t\t/; s/^    /\t\t/; s/^  /\t/' > $T/cs.lua
one_corner $T/cs.lua 'semi-trailing RL bushing' 'corner 3' 'set RL.bushing 2000' 'set RL.bushing none'
expect_exit 0 $KS -v $T/cs.lua -e 'set RR.bushing 2000' -e "save $T/cs.lua"
only_added $T/orig.lua $T/cs.lua
added > $T/got
[ "$(head -3 $T/got)" = "$(printf '\tRR = semi_trailing_arm {\n\t\tspring = 50,\n\t\tcontact = { -1285, -705, 0 },')" ] &&
  [ "$(tail -2 $T/got)" = "$(printf '\t\tbushing = 2000,\n\t},')" ] || fail "RR in the file's style: $(cat -A $T/got)"
# a file whose vehicle table is built in a loop has no axle entry to write FR after
cp $T/loop0.lua $T/loop.lua
expect_exit 1 $KS -v $T/loop.lua -e 'set RR.bushing 5000' -e "save $T/loop.lua"
expect_err_match "RR is no longer the mirror of RL, and the file writes no rear = TYPE \{ \.\.\. \} in its vehicle table to write RR = TYPE \{ \.\.\. \} after; save $T/loop\.lua force rewrites it"
cmp -s $T/loop0.lua $T/loop.lua || fail "the refused save changed the file"
# nor one whose axle's entry goes on along its line
sed -e ':a;N;$!ba' -e 's/\n  },\n\n  -- rear: [^\n]*\n  rear = multilink {/\n  }, rear = multilink {/' $V > $T/one.lua
grep -q '^  }, rear = multilink {$' $T/one.lua || fail "one.lua: the rear not on the front's last line"
cp $T/one.lua $T/one0.lua
expect_exit 1 $KS -v $T/one.lua -e 'set FR.tyre_rate 200' -e "save $T/one.lua"
expect_err_match "FR is no longer the mirror of FL, and FR = TYPE \{ \.\.\. \} \(a right corner of its own\) has no place in the file: line 33 goes on after its front entry"
cmp -s $T/one0.lua $T/one.lua || fail "the refused save changed the file"
expect_exit 1 $KS -v $T/one.lua -e 'set RR.tyre_rate 200' -e "save $T/one.lua"
expect_err_match "RR = TYPE \{ \.\.\. \} \(a right corner of its own\) has no place in the file: line 33 has more before its rear entry"
cmp -s $T/one0.lua $T/one.lua || fail "the refused save changed the file"

# ---- a table whose last entry has no ',': entries written in after it, the
# last of them without one; taken out again, the file to the byte ----
sed -e '/strut_box = {/,/^    },$/d' $V | sed -E 's/^(    N91 = .*212\}),(  -- lower arm pivot axis)$/\1\2/;
  s/^(    N12 = .*287\.9\}),$/\1/; s/^  \},$/  }/' | sed '0,/^  }$/s//  },/' > $T/nc.lua
grep -q '^    N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9}$' $T/nc.lua &&
  grep -q '212}  -- lower arm pivot axis$' $T/nc.lua && grep -c '^  }$' $T/nc.lua | grep -q '^1$' ||
  fail "nc.lua: the tables' last entries still have their ','"
cp $T/nc.lua $T/nc0.lua
save_keeps $T/nc.lua 'no last comma' '' 'set front.tyre_rate 150' 'set front.bushing 4000' 'set rear.tyre_rate 180' \
  "set rear.antiroll_bar $BAR" 'set RR.bushing 3000'
diff $T/nc0.lua $T/nc.lua > $T/diff
grep -q '^>     N91 = {1007, 367.5, 219}, N92 = {1334, 353.5, 212},  -- lower arm pivot axis$' $T/diff &&
  grep -q '^>     bushing = 4000$' $T/diff && grep -q '^>     tyre_rate = 180$' $T/diff &&
  grep -q '^>     N12 = {-1256.2, 696.6, 210.9}, N13 = {-1031.5, 552, 287.9},$' $T/diff &&
  grep -q '^>   },$' $T/diff && [ "$(tail -2 $T/nc.lua)" = "$(printf '  }\n}')" ] || fail "no last comma: $(cat $T/diff)"
# the last one written in taken out: the ',' before it goes with it
expect_exit 0 $KS -v $T/nc.lua -e 'set front.bushing none' -e 'set rear.tyre_rate none' -e "save $T/nc.lua"
grep -q '^    tyre_rate = 150$' $T/nc.lua && grep -q '^    },$' $T/nc.lua ||
  fail "the last taken out: $(diff $T/nc0.lua $T/nc.lua)"
expect_exit 0 $KS -v $T/nc.lua -e 'set front.tyre_rate none' -e 'set rear.antiroll_bar none' -e 'set RR.bushing none' \
  -e "save $T/nc.lua"
cmp -s $T/nc0.lua $T/nc.lua || fail "no last comma: not the original again: $(diff $T/nc0.lua $T/nc.lua)"
# one written in, taken out again
expect_exit 0 $KS -v $T/nc.lua -e 'set rear.tyre_rate 180' -e "save $T/nc.lua"
expect_exit 0 $KS -v $T/nc.lua -e 'set rear.tyre_rate none' -e "save $T/nc.lua"
cmp -s $T/nc0.lua $T/nc.lua || fail "one tyre rate: not the original again: $(diff $T/nc0.lua $T/nc.lua)"

# ---- a save to another file after a bar is taken away: no right corner of its own ----
expect_exit 0 $KS -v $E -e 'set front.antiroll_bar none' -e "save $T/new.lua"
grep -q 'FR = ' $T/new.lua && fail "the corner whose bar was taken away was saved as a right corner of its own"
finish
