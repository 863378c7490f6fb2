#!/bin/sh
# tests/cli/mc_summary_bounds.sh - mc summary on rows files that are not
# what mc writes: a quantity whose values are all unknown has unknown
# statistics (they were 0) and takes no other quantity's contributions away
# (a row with a value of it counts as solved); a header without rows, an
# empty file, a column given twice are errors that name the file; and a
# file of more columns or longer lines than mc writes is refused at its
# first line past the limit, in bounded memory (a 1.4 MB file of 200,000
# columns took 1 GB).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch mc_summary_bounds

# roll unknown in every row; K_FL 22.1, 22.2, 22.4 rising with d_FL_N3_z
printf 'sample,roll_deg,K_FL_N_per_mm,d_FL_N3_z_mm,d_FL_N3_x_mm\n1,,22.1,-0.1,0.3\n2,,22.2,0.05,-0.2\n3,,22.4,0.2,0.1\n' > "$T/unknown.csv"
expect_exit 0 "$KS" -v "$V" -e "mc summary $T/unknown.csv"
out > "$T/table"
for s in mean 'standard deviation' '1 %' '5 %' '50 % \(median\)' '95 %' '99 %' min max; do
  grep -Eq "^  $s +unknown +[0-9]" "$T/table" || fail "roll's $s is not unknown: $(grep -E "^  $s " "$T/table")"
done
grep -Eq '^  mean +unknown +22\.2333$' "$T/table" || fail "K_FL's mean: $(grep -E '^  mean' "$T/table")"
grep -Eq '^solved +3$' "$T/table" || fail "rows with a K_FL are not solved: $(head -c 300 "$T/table")"
expect_exit 0 "$KS" -v "$V" --json -e "mc summary $T/unknown.csv"
out > "$T/json"
T=$T "$KS" -s /dev/stdin <<'LUA' || fail "the JSON of a quantity without values"
local json = dofile("tests/json.lua")
local r = json.decode(assert(io.open(os.getenv("T") .. "/json")):read("a"))
local roll, k = r.statistics.roll, r.statistics.K_FL
for _, s in ipairs({ "mean", "sd", "p1", "p5", "p50", "p95", "p99", "min", "max" }) do
  assert(roll[s] == json.null, s .. " of roll is " .. tostring(roll[s]))
end
-- K_FL's own figures: the mean, sd (n - 1), min, median and max of its three values
local m = (22.1 + 22.2 + 22.4) / 3
assert(math.abs(k.mean - m) < 1e-12, k.mean)
assert(math.abs(k.sd - math.sqrt(((22.1 - m) ^ 2 + (22.2 - m) ^ 2 + (22.4 - m) ^ 2) / 2)) < 1e-12, k.sd)
assert(k.min == 22.1 and k.max == 22.4 and k.p50 == 22.2, "K_FL min/median/max")
-- its contributions: z ranks as K does (1), x does not (-0.5)
local c = r.contributions.K_FL
assert(#c == 2, "K_FL contributions: " .. #c)
assert(c[1].point == "FL.N3" and c[1].axis == "z" and math.abs(c[1].rank_corr - 1) < 1e-12, "first: " .. c[1].axis .. " " .. c[1].rank_corr)
assert(c[2].axis == "x" and math.abs(c[2].rank_corr + 0.5) < 1e-12, "second: " .. c[2].axis .. " " .. c[2].rank_corr)
assert(#r.contributions.roll == 0, "roll has contributions")
LUA

# its histogram has no bins: plot mc says so (gnuplot failed on no data)
expect_exit 1 "$KS" -v "$V" -e "mc summary $T/unknown.csv" -e 'plot mc roll to=terminal'
expect_err_match '^kinestat: plot mc: roll has no value in the last mc: no histogram$'

# refused FILE MESSAGE: mc summary of $T/FILE fails, naming it, with MESSAGE (an ERE)
refused() { expect_exit 1 "$KS" -v "$V" -e "mc summary $T/$1"
  expect_err_match "^kinestat: mc summary: $T/$(printf %s "$1" | sed 's/\./\\./g')$2"; }
# summed FILE N: mc summary of $T/FILE gives N samples
summed() { expect_exit 0 "$KS" -v "$V" -e "mc summary $T/$1"; expect_out_match "^samples +$2\$"; }
# values at the edge of a double (1e308 and -1e308: max - min overflows):
# no crash (a bin was (int)NaN), 30 bins from min to max (9e306 wide: bins
# 0, 22 and 29), and the mean and sd of the three, which a double holds
# (5.6667e307, 1.4012e308: their sums and squares are worked out scaled)
printf 'sample,roll_deg,d_FL_N3_z_mm\n1,1e308,1\n2,-1e308,2\n3,1.7e308,-1\n' > "$T/huge.csv"
expect_exit 0 "$KS" -v "$V" -e "mc summary $T/huge.csv" -e 'plot mc roll to=terminal' -e "export mc roll $T/h.csv"
expect_out_match '^ +min +-1\.0000e\+308$'
expect_out_match '^    mean +5\.6667e\+307$'
expect_out_match '^    standard deviation +1\.4012e\+308$'
out | unwrap | grep -Eq '^title +Zhou, Kim & Choi 2020, Tables 1-3: roll of 3 samples: mean 5\.66667e\+307, sd 1\.401e\+308 deg$' ||
  fail "the chart's title: $(out | unwrap | grep '^title')"
out | grep -Eq 'nan|inf' && fail "nan or inf in the table: $(out | grep -E 'nan|inf' | head -3)"
[ "$(wc -l < "$T/h.csv")" = 31 ] && [ "$(awk -F, '$2 != 0 { printf "%s ", $0 }' "$T/h.csv")" = 'value,count -9.55e+307,1 1.025e+308,1 1.655e+308,1 ' ] ||
  fail "the histogram of 1e308, -1e308, 1.7e308: $(awk -F, '$2 != 0' "$T/h.csv" | tr '\n' ' ')"

# a header and no rows (a JSON line is a row); an empty file; a column twice
printf 'sample,roll_deg\n' > "$T/header.csv"
refused header.csv ': a header and no rows: no sample to summarise$'
printf '{"sample":1,"roll_deg":3}\n' > "$T/one.jsonl"
summed one.jsonl 1
: > "$T/empty.csv"
refused empty.csv ': empty: not a rows file of mc'
printf 'sample,roll_deg,K_FL_N_per_mm,roll_deg\n1,3,22,3\n' > "$T/twice.csv"
refused twice.csv ":1: not a row of mc's rows file \(the column 'roll_deg' is given twice\)$"

# more columns than mc writes (1 + 82 quantities + 444 coordinates: 4 corners of 16 points, their copies on the carrier, 5 link lengths, a rocker rod and its 3 body mounts): a header of
# sample and N quantities, and a row
cols() { awk -v n="$1" 'BEGIN { s = "sample"; for (i = 1; i <= n; i++) s = s ",q" i; print s
  s = "1"; for (i = 1; i <= n; i++) s = s "," i; print s }'; }
cols 527 > "$T/cols.csv"
refused cols.csv ":1: not a row of mc's rows file \(more than 527 columns: mc writes at most 527 \(sample, 82 quantities, 444 coordinates\)\)$"
cols 526 > "$T/cols526.csv"
summed cols526.csv 1
# 200,000 columns and a row of them (1.4 MB), and a line without an end
# (3 MB): refused at once, in a memory limit far below what they took
# (written a column at a time: a string grown 200,000 times costs minutes)
awk 'BEGIN { printf "sample"; for (i = 1; i <= 200000; i++) printf ",q%d", i; printf "\n1"
  for (i = 1; i <= 200000; i++) printf ","; printf "\n" }' > "$T/wide.csv"
head -c 3000000 /dev/zero | tr '\0' 1 > "$T/long.csv"
# (a sanitizer build reserves more address space than any limit: no limit
# there; the probe without the sanitizer's report file)
lim=; (ulimit -v 262144 && ASAN_OPTIONS= UBSAN_OPTIONS= "$KS" --version) > /dev/null 2>&1 && lim='ulimit -v 262144 &&'
for f in wide long; do
  expect_exit 1 sh -c "$lim exec \"\$0\" -v \"\$1\" -e \"mc summary \$2\"" "$KS" "$V" "$T/$f.csv"
  expect_err_match "^kinestat: mc summary: $T/$f\.csv:1: not a row of mc's rows file \(a line of more than 67456 bytes: mc writes shorter ones\)$"
done
finish
