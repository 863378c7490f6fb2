# Every angle in degrees is written with fixed decimals, however small: the
# MacPherson vehicle's pitch at AY 0.7 is -0.00029 deg (its JSON), shown
# -0.0003 deg as roll is 0.6329, never -2.9083e-04; so in the iterations,
# the travel's camber and toe, and the other commands' angles. A length that
# small keeps its digits (heave 9.6799e-05 mm at AY 0.1 with model=linkage).
. tests/lib.sh
scratch angles_fixed
M=vehicles/macpherson.lua
expect_exit 0 "$KS" -v "$M" --json -e 'corner 0.7'
pitch=$(out | sed -n 's/^{"ay":0\.7,"ax":0,"model":"paper","roll_deg":[^,]*,"pitch_deg":\([^,]*\),.*/\1/p')
[ "$(printf '%.4f' "$pitch")" = -0.0003 ] || fail "the JSON's pitch '$pitch' is not -0.0003 to 4 decimals"
expect_exit 0 "$KS" -v "$M" -e 'corner 0.7' -e 'show iterations'
expect_out_match '^pitch +-0\.0003 +deg$'
expect_out_match '^roll +0\.6329 +deg$'
# show iterations: the pitch column in fixed decimals (iteration 4)
expect_out_match '^ 4 +0\.6329 +-0\.0003 +0\.0700 '
# no angle in degrees with an exponent in the tables of the commands that show angles
for c in 'corner 0.1' 'corner 0.1 model=linkage' 'analyze 0.1' 'geometry' 'travel front -0.01 0.01 0.01' \
  'steer 0.01' 'compare 0.1'; do
  expect_exit 0 "$KS" -v "$M" -e baseline -e 'set front.N3 dz=+0.001' -e "$c"
  out | grep -E '[0-9]e[-+][0-9]+ +deg$' > "$T/bad" && fail "$c: an angle with an exponent: $(head -2 "$T/bad")"
  # (the columns of a chart's rows: a *_deg column)
  out | awk '/^ *travel_mm|^ *rack_mm/ { n = split($0, h, " "); next } n && NF == n {
      for (i = 1; i <= n; i++) if (h[i] ~ /_deg$/ && $i ~ /e[-+]/) { print; exit 1 } }' > "$T/bad" ||
    fail "$c: an angle column with an exponent: $(head -2 "$T/bad")"
done
expect_exit 0 "$KS" -v "$M" -e 'travel front -0.01 0.01 0.01'
expect_out_match '^ +-0\.0100 +0\.0002 +0\.0000 +4\.0490 '
# a small length keeps its digits
expect_exit 0 "$KS" -v "$M" -e 'corner 0.1 model=linkage'
expect_out_match '^heave +9\.6799e-05 +mm$'
finish
