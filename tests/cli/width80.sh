# Every table kinestat prints is at most 80 columns wide: help
# and help COMMAND of every command, every show, analyze, corner (with its
# check and its iteration history), opt, sweep, compare, explain, the
# changes of the model, on the paper's vehicle and on the elastic one.
. tests/lib.sh
scratch width
export KINESTAT_INIT=
set -- -e help -e 'help terms'
for c in $("$KS" --help | sed -n '/^Commands/,$p' | awk 'NR > 1 && /^  [a-z]/ { print $1 }'); do set -- "$@" -e "help $c"; done
set -- "$@" -e 'show hardpoints' -e 'show corners' -e 'show vehicle' -e 'corner 3 check history' -e 'show result' \
  -e 'show iterations' -e 'analyze 3' -e 'opt strut both' -e 'opt strut both objective=roll' -e 'sweep ay 0 7 1' \
  -e 'sweep front.N3 z 600 700 50 corner' -e 'sweep RL.N13 x -1100 -1000 50' -e baseline -e 'set front.N3 dz=5' \
  -e compare -e 'show screw FL' -e 'show screw RR' -e 'explain analyze' -e 'explain corner' -e 'explain opt' \
  -e "export sweep $T/s.csv" -e "save $T/saved.lua" -e undo -e redo -e 'select RL' -e 'spring RR off'
for v in vehicles/zhou2020.lua vehicles/elastic_zhou2020.lua vehicles/macpherson.lua; do
  expect_exit 0 "$KS" "$v" "$@"
  [ "$(wc -l < /tmp/ks_out.$$)" -gt 600 ] || fail "$v: too little output ($(wc -l < /tmp/ks_out.$$) lines)"
  awk -v v="$v" 'length($0) > 80 { print "     FAIL: " v ": " length($0) " columns: " $0; bad = 1 } END { exit bad }' \
    /tmp/ks_out.$$ || fails=$((fails + 1))
done
# the iteration history is behind a word: not in corner's table, in its JSON
expect_exit 0 "$KS" "$V" -e 'corner 3'
grep -q '^iterations$' /tmp/ks_out.$$ && fail "corner 3 shows the iteration table"
expect_exit 0 "$KS" "$V" -e 'corner 3 history'
expect_out_match '^ 6 +3\.0526 +0\.0054 +1\.3608 '
expect_exit 0 "$KS" "$V" --json -e 'corner 3'
expect_out_match '"history":\[\{"roll_deg":0,'
# a tiny value prints as 0, one format a column (the pitch of analyze is 0 to 1e-17)
expect_exit 0 "$KS" "$V" -e 'analyze 3'
expect_out_match '^pitch q5 +0\.0000 +deg$'
grep -Eq 'e-1[0-9]|-0\.0000' /tmp/ks_out.$$ && fail "a tiny value printed as it is: $(grep -E 'e-1[0-9]|-0\.0000' /tmp/ks_out.$$ | head -2)"
finish
