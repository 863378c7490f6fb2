# vehicles/elastic_zhou2020.lua's comments state its numbers: the steel bar
# its comment gives (diameter = D, active_length = L) has the rate the file
# uses (20 N m/deg, to 0.1 %), and it cites nothing outside the repository.
. tests/lib.sh
E=vehicles/elastic_zhou2020.lua
T=$(mktemp -d); trap 'rm -rf "$T"' EXIT
steel=$(grep -o 'diameter = [0-9.]*, *$\|diameter = [0-9.]*,' "$E" | head -n 1 | grep -o '[0-9.]*')
len=$(grep -o 'active_length = [0-9.]*' "$E" | head -n 1 | grep -o '[0-9.]*$')
[ -n "$steel" ] && [ -n "$len" ] || fail "the bar's comment names no diameter and active_length"
rate=$(grep -o 'rate = [0-9.]*, link_on' "$E" | grep -o '[0-9.]*')
[ "$rate" = 20 ] || fail "the front bar's rate is $rate, not 20"
sed "s/rate = $rate, link_on/diameter = $steel, active_length = $len, link_on/" "$E" > "$T/steel.lua"
expect_exit 0 $KS -v "$T/steel.lua" -e 'analyze 3'
expect_out_match '^anti-roll bars +front 20\.0[01] N m/deg, rear none$'
# the bar of 1 m its comment compares with: 31.83 N m/deg
sed "s/rate = $rate, link_on/diameter = $steel, active_length = 1000, link_on/" "$E" > "$T/steel1m.lua"
expect_exit 0 $KS -v "$T/steel1m.lua" -e 'analyze 3'
expect_out_match '^anti-roll bars +front 31\.83 N m/deg, rear none$'
grep -q '31\.83' "$E" || fail "the comment does not give the 1 m bar's 31.83"
grep -qi 'spec' "$E" && fail "the vehicle file cites a document outside the repository"
finish
