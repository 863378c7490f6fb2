# Anti-roll bars, tyre rates and bushings added, changed and taken away by
# set, with undo, and written by save.  The figures: the elastic vehicle's
# front bar (vehicles/elastic_zhou2020.lua: pivot 1200 560 230, arm 1380 560
# 240, link 1380 600 400, rate 20 N m/deg; its roll stiffness at the wheels
# 1365.36126432871 N m/deg) taken away and given again by set gives the
# file's own figures to the bit (analyze's bar_Nm_per_deg, the JSON's
# shortest round-trip digits); a saved bar loads to the same figures.
. tests/lib.sh
scratch set_parts
E=vehicles/elastic_zhou2020.lua
BAR='pivot 1200 560 230 arm 1380 560 240 link 1380 600 400 rate 20'
bar_of() { out | grep -o '"front":{[^}]*"bar_Nm_per_deg":[-0-9.e+]*' | grep -o '"bar_Nm_per_deg":[-0-9.e+]*'; }

expect_exit 0 $KS -v $E --json -e 'analyze'
[ "$(bar_of)" = '"bar_Nm_per_deg":1365.36126432871' ] || fail "the file's bar: $(bar_of)"
# taken away: no bar; given again: the file's figure to the bit
expect_exit 0 $KS -v $E --json -e 'set front.antiroll_bar none' -e 'analyze'
[ "$(bar_of)" = '"bar_Nm_per_deg":0' ] || fail "no bar after none: $(bar_of)"
expect_exit 0 $KS -v $E --json -e 'set front.antiroll_bar none' -e "set front.antiroll_bar $BAR" -e 'analyze'
expect_out_match "\"changed\":\"set front\\.antiroll_bar $BAR\""
[ "$(bar_of)" = '"bar_Nm_per_deg":1365.36126432871' ] || fail "the bar given again: $(bar_of)"
# on a corner the bar is the axle's; undo takes the bar away again
expect_exit 0 $KS -v $V --json -e "set FL.antiroll_bar $BAR" -e 'show hardpoints' -e 'undo' -e 'analyze'
expect_out_match '"FR":\{[^}]*"type":"double_wishbone"'
[ "$(bar_of)" = '"bar_Nm_per_deg":0' ] || fail "undo left a bar: $(bar_of)"
expect_out_match '"undone":"set FL\.antiroll_bar pivot 1200'
# the paper's vehicle given the elastic file's bar: the same bar figure as
# the elastic vehicle (the bar's own stiffness at the wheels does not
# depend on the tyres and bushings), saved and loaded again to the bit
expect_exit 0 $KS -v $V --json -e "set front.antiroll_bar $BAR" -e 'analyze' -e "save $T/withbar.lua"
b1=$(bar_of)
expect_exit 0 $KS -v $T/withbar.lua --json -e 'analyze'
[ "$(bar_of)" = "$b1" ] || fail "saved and loaded: $(bar_of), was $b1"
grep -q 'antiroll_bar = {' $T/withbar.lua || fail "save wrote no antiroll_bar"
# refused, the model unchanged: a word missing, a bad number, a pivot on the arm's end, nothing to take away
expect_exit 1 $KS -v $V -e 'set front.antiroll_bar pivot 1200 560 230 arm 1380 560 240 rate 20'
expect_err_match '^kinestat: set front\.antiroll_bar: link is missing \(a bar is pivot X Y Z arm X Y Z link X Y Z rate R\)$'
expect_exit 1 $KS -v $V -e 'set front.antiroll_bar pivot 1200 x 230 arm 1380 560 240 link 1380 600 400 rate 20'
expect_err_match "pivot's Y \(mm\) must be a finite number, not 'x'"
expect_exit 1 $KS -v $V -e 'set front.antiroll_bar pivot 1380 560 240 arm 1380 560 240 link 1380 600 400 rate 20'
expect_err_match 'antiroll_bar: the pivot lies on the arm.s end'
expect_exit 1 $KS -v $V -e 'set front.antiroll_bar pivot 1200 560 230 arm 1380 560 240 link 1380 600 400 rate 0'
expect_err_match 'antiroll_bar\.rate'
expect_exit 1 $KS -v $V -e 'set front.antiroll_bar none'
expect_err_match '^kinestat: set front\.antiroll_bar: the front has no anti-roll bar to take away$'

# tyre rates and bushings: added, changed, taken away, undone
expect_exit 0 $KS -v $V --json -e 'set rear.tyre_rate 200' -e 'set rear.tyre_rate 250' -e 'show hardpoints' \
  -e 'set rear.tyre_rate none' -e 'undo' -e "save $T/tyres.lua"
expect_out_match '"changed":"set rear\.tyre_rate none"'
grep -q 'tyre_rate = 250' $T/tyres.lua || fail "save did not write the rear tyre rate 250"
expect_exit 0 $KS -v $T/tyres.lua --json -e 'set rear.tyre_rate none' -e "save $T/notyres.lua force"
grep -q 'tyre_rate' $T/notyres.lua && fail "a tyre rate taken away was saved"
# (one link rigid among elastic ones is no model: refused naming it)
expect_exit 1 $KS -v $E -e 'set FL.bushings.N7 none'
expect_err_match 'set FL\.bushings\.N7: front corner FL: bushing N6-N7: 0 N/mm is not a rate > 0'
expect_exit 0 $KS -v $E -e 'set front.bushing none' -e "save $T/nobush.lua"
grep -A20 'front = ' $T/nobush.lua | grep -q 'bushing' && fail "the front bushings taken away were saved"
expect_exit 1 $KS -v $V -e 'set front.bushing none'
expect_err_match '^kinestat: set front\.bushing: the front has no bushing to take away$'

# save into a hand-written file: a changed bar rate in place (its comments
# kept); a bar added is written into the axle's table (tests/cli/save_parts.sh
# has the layouts), and force writes the file anew
cp $E $T/hand.lua
expect_exit 0 $KS -v $T/hand.lua -e 'set front.antiroll_bar.rate 25' -e "save $T/hand.lua"
expect_out_match 'numbers rewritten in place \(comments kept\) +1$'
[ "$(grep -c -- '--' $T/hand.lua)" = "$(grep -c -- '--' $E)" ] || fail "the comments were not kept"
cp $V $T/paper.lua
expect_exit 0 $KS -v $T/paper.lua -e "set front.antiroll_bar $BAR" -e "save $T/paper.lua"
expect_out_match '^parts written in or taken out +1$'
[ "$(diff $V $T/paper.lua | grep -c '^>')" = 4 ] && ! diff $V $T/paper.lua | grep -q '^<' ||
  fail "the bar was not written in as four lines: $(diff $V $T/paper.lua)"
expect_exit 0 $KS -v $T/paper.lua --json -e 'analyze'
[ "$(bar_of)" = "$b1" ] || fail "saved in place: $(bar_of), want $b1"
cp $V $T/paper.lua
expect_exit 0 $KS -v $T/paper.lua -e "set front.antiroll_bar $BAR" -e "save $T/paper.lua force"
expect_exit 0 $KS -v $T/paper.lua --json -e 'analyze'
[ "$(bar_of)" = "$b1" ] || fail "forced save: $(bar_of), want $b1"
finish
