# Bad input of the bars, tyres and bushings, through vehicle files and set: a
# drop link that cannot close at some travel, a bar's pivot on its arm's end,
# a zero or negative rate or tyre rate, a bushing that makes the compliance
# singular.  One message naming the file (and the item's line), axle or corner
# and item; exit status 1; the live model unchanged; never a NaN.
. tests/lib.sh
. tests/rollstiff_lib.sh
E=vehicles/elastic_zhou2020.lua
nonan() { grep -qi nan /tmp/ks_out.$$ /tmp/ks_err.$$ && fail "a NaN: $(err) $(out | head -c 200)"; }
# refused DESCRIPTION REGEX FILE: loading FILE fails with one message matching REGEX
refused() {
  expect_exit 1 $KS -v "$3" -e 'show vehicle'
  expect_err_match "$2"
  [ "$(wc -l < /tmp/ks_err.$$)" = 1 ] || fail "$1: not one message: $(err)"
  nonan
}

# a bar whose pivot lies on the arm's end (along the bar's axis Y)
variant pivot 'antiroll_bar = { pivot = {1200, 560, 230}, arm = {1200, 600, 230}, link = {1380, 600, 400}, rate = 20 }' ""
refused "pivot on the arm's end" "^kinestat: $T/pivot\.lua:$(line_of "$T/pivot.lua" "antiroll_bar ="): front corner FL: antiroll_bar: the pivot lies on the arm's end" "$T/pivot.lua"
# zero or negative rates and tyre rates
variant rate0 "${BAR%rate = 20 \}}rate = 0 }" ""
refused "bar rate 0" "^kinestat: $T/rate0\.lua:$(line_of "$T/rate0.lua" "antiroll_bar ="): front corner FL: antiroll_bar\.rate: 0 N m/deg is not a rate > 0 up to 100000 N m/deg$" "$T/rate0.lua"
variant rateneg "${BAR%rate = 20 \}}rate = -20 }" ""
refused "bar rate < 0" "rateneg\.lua:$(line_of "$T/rateneg.lua" "antiroll_bar ="): front corner FL: antiroll_bar\.rate: -20 N m/deg is not a rate > 0 up to 100000 N m/deg$" "$T/rateneg.lua"
variant tyre0 "tyre_rate = 0" ""
refused "tyre rate 0" "tyre0\.lua:$(line_of "$T/tyre0.lua" "tyre_rate ="): front corner FL: tyre_rate: 0 N/mm is not a rate > 0 up to 1e\+06 N/mm$" "$T/tyre0.lua"
variant tyreneg "" "tyre_rate = -150"
refused "tyre rate < 0" "tyreneg\.lua:$(line_of "$T/tyreneg.lua" "tyre_rate ="): rear corner RL: tyre_rate: -150 N/mm is not a rate > 0 up to 1e\+06 N/mm$" "$T/tyreneg.lua"
variant tyrestr "tyre_rate = '150'" ""
refused "tyre rate a string" "tyrestr\.lua:$(line_of "$T/tyrestr.lua" "tyre_rate ="): front corner FL: tyre_rate: expected a number \(N/mm, vertical; leave it out for a rigid tyre\), got string$" "$T/tyrestr.lua"
# one wording for a rate, whoever checks it (the file's and set's, the core's)
variant bushneg "bushing = 5000, bushings = { N91 = -1 }" ""
refused "one link's bushing < 0" "bushneg\.lua:$(line_of "$T/bushneg.lua" "bushings ="): front corner FL: bushings\.N91: -1 N/mm is not a rate > 0 up to 1e\+06 N/mm$" "$T/bushneg.lua"
variant bush0 "" "bushing = 0"
refused "bushing 0" "bush0\.lua:$(line_of "$T/bush0.lua" "bushing ="): rear corner RL: bushing: 0 N/mm is not a rate > 0 up to 1e\+06 N/mm$" "$T/bush0.lua"
# the rate > 0 check is written once, in the core (susp_rate_check); the
# vocabulary checks only that a rate is a number
where=$(grep -n '"[^"]*\(is not a rate\|expected a number > 0\|vertical rate\)' src/*/*.c lua/*.lua)
[ "$(printf '%s\n' "$where" | grep -c .)" = 1 ] && printf '%s\n' "$where" | grep -q '^src/core/suspension\.c:.*is not a rate > 0 up to' ||
  fail "the rate > 0 check is not written once, in src/core/suspension.c: $where"
# a bushing rate that makes the carrier's compliance singular
variant soft "bushing = 5000, bushings = { N91 = 1e-9 }" ""
refused "singular compliance" "soft\.lua:$(line_of "$T/soft.lua" "bushing ="): front corner FL: bushing N8-N91: its rate 1e-09 N/mm makes the carrier's compliance singular \(the stiffest link 5000 N/mm, the strut 30 N/mm\)$" "$T/soft.lua"

# a refused file leaves the live model as it was (line mode goes on; exit status 1)
printf 'save %s\nload %s\nload %s\nsave %s\n' "$T/a.lua" "$T/pivot.lua" "$T/soft.lua" "$T/b.lua" > "$T/in"
expect_exit 1 sh -c "$KS $E < $T/in"
expect_err_match "pivot\.lua:$(line_of "$T/pivot.lua" "antiroll_bar ="): front corner FL: antiroll_bar: the pivot lies on the arm's end"
expect_err_match "soft\.lua:$(line_of "$T/soft.lua" "bushing ="): front corner FL: bushing N8-N91"
cmp -s "$T/a.lua" "$T/b.lua" || fail "a refused file changed the live model"

# the same through set: refused with the axle or corner and the item, the model unchanged
# bad_set REGEX COMMAND...: the last command fails with REGEX; the model saved before and after is the same
bad_set() {
  re=$1; shift
  printf '%s\n' "save $T/a.lua" "$@" "save $T/b.lua" > "$T/in"
  expect_exit 1 sh -c "$KS $E < $T/in"
  expect_err_match "$re"
  [ "$(wc -l < /tmp/ks_err.$$)" = 1 ] || fail "$*: not one message: $(err)"
  cmp -s "$T/a.lua" "$T/b.lua" || fail "$*: the refused set changed the model"
  nonan
}
bad_set "^kinestat: set front: front corner FL: antiroll_bar: the pivot lies on the arm's end" 'set front.antiroll_bar.arm 1200 600 230'
bad_set "^kinestat: set FL: antiroll_bar\.rate: 0 N m/deg is not a rate > 0 up to 100000 N m/deg$" 'set FL.antiroll_bar.rate 0'
bad_set "^kinestat: set front: antiroll_bar\.rate: -5 N m/deg is not a rate > 0 up to 100000 N m/deg$" 'set front.antiroll_bar.rate -5'
bad_set "^kinestat: set RR: tyre_rate: 0 N/mm is not a rate > 0 up to 1e\+06 N/mm$" 'set RR.tyre_rate 0'
bad_set "^kinestat: set rear: tyre_rate: -150 N/mm is not a rate > 0 up to 1e\+06 N/mm$" 'set rear.tyre_rate -150'
bad_set "^kinestat: set front: bushing: 0 N/mm is not a rate > 0 up to 1e\+06 N/mm$" 'set front.bushing 0'
bad_set "^kinestat: set RL: bushings\.N12: 'N12' is not a link's body joint of a multi-link \(N5, N7, N9, N11, N13\)$" 'set RL.bushings.N12 5000'
bad_set "^kinestat: set rear: antiroll_bar\.rate: the rear axle has no anti-roll bar" 'set rear.antiroll_bar.rate 20'
bad_set "^kinestat: set RL: antiroll_bar\.link: rear corner RL has no anti-roll bar end$" 'set RL.antiroll_bar.link 1 2 3'
bad_set "^kinestat: set FL: tyre_rate: 1e\+09 N/mm is not a rate > 0 up to 1e\+06 N/mm$" 'set FL.tyre_rate 1e9'
printf '%s\n' "save $T/a.lua" 'set FL.tyre_rate nan' "save $T/b.lua" > "$T/in"
expect_exit 1 sh -c "$KS $E < $T/in"
expect_err_match "^kinestat: set: RATE \(N/mm\) must be a finite number, not 'nan'; usage: set POINT RATE$"
cmp -s "$T/a.lua" "$T/b.lua" || fail "set FL.tyre_rate nan changed the model"
# the paper's front with bushings: one too soft makes the compliance singular
printf '%s\n' 'set front.bushing 5000' "save $T/a.lua" 'set front.bushings.N91 1e-9' "save $T/b.lua" > "$T/in"
expect_exit 1 sh -c "$KS $V < $T/in"
expect_err_match "^kinestat: set front: front corner FL: bushing N8-N91: its rate 1e-09 N/mm makes the carrier's compliance singular"
cmp -s "$T/a.lua" "$T/b.lua" || fail "a singular bushing changed the model"

# a drop link that cannot close at some travel: named, with the wheel travel, by
# corner and by every sweep of AY; analyze (the design position) still stands
variant reach 'antiroll_bar = { pivot = {1200, 600, 300}, arm = {1380, 600, 300}, link = {1479.452190, 600, 310.452846}, rate = 20 }' ""
expect_exit 0 $KS -v "$T/reach.lua" -e 'corner 1' -e 'analyze 3'
expect_exit 1 $KS -v "$T/reach.lua" -e 'corner 3'
expect_err_match "^kinestat: corner: at AY = 3 m/s\^2: iteration 1: front corner FR: antiroll_bar: the drop link arm-link \(100\.0 mm\) cannot close at wheel travel \+13\.[0-9] mm \(\+ bump\): the arm's end stays between"
nonan
# (a sweep keeps the rows before the failing step, and says why it stopped)
expect_exit 0 $KS --json -v "$T/reach.lua" -e 'sweep ay 0 4 1'
expect_out_match '"complete":false,"stopped":"at AY = 2 m/s\^2: iteration 1: front corner FR: antiroll_bar: the drop link arm-link \(100\.0 mm\) cannot close at wheel travel \+8\.8 mm'
expect_exit 1 $KS -v "$T/reach.lua" -e 'sweep ay 2 4 1'
expect_err_match "^kinestat: sweep: at AY = 2 m/s\^2: iteration 1: front corner FR: antiroll_bar: the drop link arm-link \(100\.0 mm\) cannot close at wheel travel \+8\.8 mm"
expect_exit 1 $KS -v "$T/reach.lua" -e 'export loads 0 4 1 /dev/null'
expect_err_match "^kinestat: export: at AY = 2 m/s\^2: iteration 1: front corner FR: antiroll_bar: the drop link"
# and through set: a drop link's end moved onto the arm's line, where it cannot turn the arm
bad_set "^kinestat: set front: front corner FL: antiroll_bar: the drop link arm-link is in line with the arm" \
  'set front.antiroll_bar.link 1560 560 250'
finish
