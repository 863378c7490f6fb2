# The import of a whole Chrono vehicle file whose two axles are of one
# template (tests/data/chrono/vehicle/Vehicle_DoubleWishbone.json: the double
# wishbone of the paper's Table 2 front and rear, as Chrono's HMMWV) prints
# its per-axle record within 80 columns, piped: each axle a section, each
# label on the line of its value, a long text wrapped under its first row
# (it was a table of two columns as wide as the longest text, 485 columns).
# The figures from the data files: the spring 30000 N/m = 30 N/mm; the
# chassis's centroid x = (600 x 0.2 + 400 x -0.05) / 1000 = 0.1 m, so the
# front axle at 1.34 m is placed at 1340 - 100 = 1240 mm, the rear at -1440;
# the wheel centres 300 mm up (tyre_radius=300).
. tests/lib.sh
scratch import_table
D=tests/data/chrono
expect_exit 0 "$KS" -e "import chrono $D/vehicle/Vehicle_DoubleWishbone.json tyre_radius=300"
out > "$T/table"
# no row wider than 80 columns but one whose value (from column 34) is a
# single word, a path
awk 'length($0) > 80 && substr($0, 34) ~ / / { print; bad = 1 } END { exit bad }' "$T/table" > "$T/wide" ||
  fail "a row wider than 80 columns: $(head -2 "$T/wide" | cut -c1-120)"
awk 'length($0) > 100 { bad = 1 } END { exit bad }' "$T/table" || fail "a row wider than 100 columns"
for axle in front rear; do
  awk -v a="  $axle" '$0 == a { on = 1; next } on && /^  [^ ]/ { exit } on' "$T/table" > "$T/$axle"
  [ -s "$T/$axle" ] || fail "no section '  $axle': $(head -40 "$T/table")"
  grep -Eq '^    file +tests/data/chrono/DoubleWishbone\.json$' "$T/$axle" || fail "$axle: the file row: $(head -3 "$T/$axle")"
  grep -Eq '^    spring rate +30\.0000 +N/mm$' "$T/$axle" || fail "$axle: the spring rate row"
  grep -Eq '^    rate from +Spring Coefficient$' "$T/$axle" || fail "$axle: rate from"
  grep -Eq '^    kinestat type +double_wishbone$' "$T/$axle" || fail "$axle: its type"
  # a long text: its first row beside its label, the rest under it at column 34
  grep -A1 -E '^    what was not taken +not taken: masses \(Spindle, Upright, Upper$' "$T/$axle" |
    tail -1 | grep -Eq '^ {33}Control Arm, Lower Control Arm\); centres of$' || fail "$axle: the wrapped text"
done
grep -Eq '^    template \+ offset = vehicle +1240\.0000 +0\.0000 +300\.0000 +mm$' "$T/front" || fail "the front's offset"
grep -Eq '^    template \+ offset = vehicle +-1440\.0000 +0\.0000 +300\.0000 +mm$' "$T/rear" || fail "the rear's offset"
# the JSON is as it was: both axles, each with its figures
expect_exit 0 "$KS" --json -e "import chrono $D/vehicle/Vehicle_DoubleWishbone.json tyre_radius=300"
out | grep -q '"axles":{"front":{"file":"tests/data/chrono/DoubleWishbone.json",' || fail "the JSON's front axle"
out | grep -q '"rear":{"file":"tests/data/chrono/DoubleWishbone.json",' || fail "the JSON's rear axle"
# the paper's corners table still stands side by side
expect_exit 0 "$KS" -v vehicles/zhou2020.lua -e 'show vehicle'
expect_out_match '^  type         double_wishbone double_wishbone       multilink       multilink$'
finish
