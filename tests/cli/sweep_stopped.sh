# A sweep or a plot whose step fails keeps the rows before it and
# says where and why it stopped: the paper's vehicle corners up to AY = 10
# m/s^2 (roll 10.3537 deg), and at 12 its rear-left tie link N6-N7 cannot
# reach; a point sweep stops where a coordinate leaves the range.  The kept
# rows are the sweep's for plot sweep and export sweep.  A first step that
# fails is an error, as is an interrupt.
. tests/lib.sh
scratch stopped
export KINESTAT_INIT=
expect_exit 0 "$KS" "$V" -e 'sweep ay 0 30 2' -e "export sweep $T/s.csv"
expect_out_match '^ 10\.0000 +10\.3537 +0\.1583 +13\.7831 '
expect_out_match '^complete +no$'
expect_out_match '^stopped +at AY = 12 m/s\^2: iteration 2: rear corner RL:$'
expect_out_match 'the 6 rows before it are kept$'
[ "$(wc -l < "$T/s.csv")" = 7 ] || fail "export sweep: not the 6 rows kept: $(cat "$T/s.csv")"
"$KS" "$V" --json -e 'sweep ay 0 30 2' > "$T/j"
grep -q '"complete":false,"stopped":"at AY = 12 m/s^2: iteration 2: rear corner RL: cannot close: link N6-N7 cannot reach' "$T/j" || fail "JSON: $(head -c 300 "$T/j")"
# a point sweep
expect_exit 0 "$KS" "$V" -e 'sweep front.N3 z 672 2000672 500000'
expect_out_match '^ +500672\.0000 +28\.3686 +0\.9724 '
expect_out_match '^stopped +at front\.N3 z = 1\.00067e\+06 mm: front corner$'
# plot gradient: its rows too (export gradient writes what plot draws)
expect_exit 0 "$KS" "$V" -e "export gradient 0 30 2 $T/g.csv"
[ "$(wc -l < "$T/g.csv")" = 7 ] || fail "export gradient: not the 6 rows kept"
# the first step failing: an error, no rows
expect_exit 1 "$KS" "$V" -e 'sweep ay 12 30 2'
expect_err_match '^kinestat: sweep: at AY = 12 m/s\^2: iteration 2: rear corner RL: cannot close'
finish
