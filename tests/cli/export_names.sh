#!/bin/sh
# tests/cli/export_names.sh - the files that export, mc's and doe's rows= and
# plot ... to FILE may write: a name of their formats only (export .csv,
# rows= .csv or .jsonl, a chart .png, .svg or .pdf); never the file of the
# vehicle loaded; an existing file only when kinestat wrote it (its header,
# or a chart's format) or it is empty; every refusal names the file, says
# how to go on, writes nothing and is said before anything is computed.
# A device, a FIFO or /dev/stdout is written in place whatever its name.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch export_names
cp "$V" "$T/v.lua"
cp "$T/v.lua" "$T/keep.lua"
printf 'date,amount\n2026-01-01,12.50\n' > "$T/mine.csv"; cp "$T/mine.csv" "$T/mine.was"
ks() { "$KS" -v "$T/v.lua" -e 'corner 3' "$@"; }
unchanged() { # unchanged FILE COPY WHAT
  cmp -s "$1" "$2" || fail "$3: $1 was changed: $(head -c 200 "$1")"
}

# the vehicle file loaded, named as mc's or doe's rows= or as export's file: refused, left whole
expect_exit 1 "$KS" -v "$T/v.lua" -e 'mc 3 quantities=roll rows=v.lua' -e 'show vehicle'
expect_err_match "^kinestat: mc: rows: 'v.lua': the rows are written as CSV \(\.csv\) or JSON lines \(\.jsonl\); give a name that ends in \.csv or \.jsonl \(nothing was written\)$"
out | grep -q '^samples' && fail "mc ran before its rows file was refused"
expect_exit 1 "$KS" -v "$T/v.lua" -e "mc 3 quantities=roll rows=$T/v.lua"
expect_exit 1 ks -e "export travel front -10 10 5 $T/v.lua"
expect_err_match "^kinestat: export: '$T/v.lua': the data is written as CSV \(\.csv\); give a name that ends in \.csv"
expect_exit 1 ks -e "doe front.N3.z 650 700 25 quantities=roll rows=$T/v.lua"
expect_err_match "^kinestat: doe: rows: '$T/v.lua': the rows are written as CSV"
unchanged "$T/v.lua" "$T/keep.lua" "the vehicle file"
# a name of another format writes nothing (x.txt was written as CSV)
expect_exit 1 ks -e "mc 3 quantities=roll rows=$T/x.txt"
expect_exit 1 ks -e "export roll $T/x.txt"
[ -e "$T/x.txt" ] && fail "rows= or export wrote x.txt"
# a vehicle file named .csv is still never replaced: by name, or through a link
cp "$T/v.lua" "$T/car.csv"; ln -s car.csv "$T/link.csv"
for f in car.csv link.csv; do
  expect_exit 1 "$KS" -v "$T/car.csv" -e "mc 3 quantities=roll rows=$T/$f"
  expect_err_match "^kinestat: mc: rows: '$T/$f' is the file of the vehicle loaded: nothing was written; give another name$"
  expect_exit 1 "$KS" -v "$T/car.csv" -e 'corner 3' -e "export roll $T/$f"
  expect_err_match "^kinestat: export: '$T/$f' is the file of the vehicle loaded"
done
unchanged "$T/car.csv" "$T/keep.lua" "the vehicle file car.csv"
# a CSV kinestat did not write: refused, saying how to go on
for line in "mc 3 quantities=roll rows=$T/mine.csv" "doe front.N3.z 650 700 25 quantities=roll rows=$T/mine.csv" \
    "export roll $T/mine.csv"; do
  expect_exit 1 ks -e "$line"
  expect_err_match "'$T/mine\.csv' exists and kinestat did not write it \(its first line is not the header of kinestat's CSV or JSON lines\): nothing was written; give another name, or remove the file to replace it$"
done
unchanged "$T/mine.csv" "$T/mine.was" "a CSV kinestat did not write"
# ... and a chart's name that holds no chart
cp "$T/mine.csv" "$T/notes.png"
expect_exit 1 ks -e "plot roll to $T/notes.png"
expect_err_match "^kinestat: plot: '$T/notes\.png' exists and kinestat did not write it \(it is not a PNG, SVG or PDF file\)"
unchanged "$T/notes.png" "$T/mine.was" "a text file named .png"

# what kinestat wrote it replaces: the rows of one run by the rows of
# another, an export by another export or by rows, JSON lines by JSON
# lines; an empty file; the new content whole (the paper's roll 3.0526 at AY 3)
expect_exit 0 ks -e "mc 3 quantities=roll rows=$T/m.csv" -e "mc 4 quantities=roll seed=2 rows=$T/m.csv"
[ "$(head -n 1 "$T/m.csv" | cut -d, -f1-2)" = sample,roll_deg ] && [ "$(wc -l < "$T/m.csv")" = 5 ] ||
  fail "the second mc's rows did not replace the first's: $(head -c 200 "$T/m.csv")"
expect_exit 0 ks -e "export roll $T/m.csv"
[ "$(head -n 1 "$T/m.csv")" = iteration,roll_deg,pitch_deg ] && grep -Eq '^6,3\.052579558,' "$T/m.csv" ||
  fail "export did not replace the rows file: $(head -c 200 "$T/m.csv")"
expect_exit 0 ks -e "doe front.N3.z 650 700 25 quantities=roll rows=$T/m.csv"
[ "$(head -n 1 "$T/m.csv")" = variant,roll_deg,front_N3_z_mm ] || fail "doe did not replace the export: $(head -c 200 "$T/m.csv")"
expect_exit 0 ks -e "mc 2 quantities=roll rows=$T/m.jsonl" -e "doe front.N3.z 650 700 25 quantities=roll rows=$T/m.jsonl"
[ "$(head -c 12 "$T/m.jsonl")" = '{"variant":1' ] || fail "doe's JSON lines did not replace mc's: $(head -c 200 "$T/m.jsonl")"
expect_exit 0 ks -e "mc 2 quantities=roll rows=$T/UPPER.JSONL" -e "mc summary $T/UPPER.JSONL"
[ "$(head -c 10 "$T/UPPER.JSONL")" = '{"sample":' ] || fail "a name in capitals: not JSON lines: $(head -c 100 "$T/UPPER.JSONL")"
: > "$T/empty.csv"
expect_exit 0 ks -e "export roll $T/empty.csv"
[ "$(grep -c '^[0-9]' "$T/empty.csv")" = 7 ] || fail "an empty file was not replaced by the roll CSV"
# every chart's export replaces an earlier export of its own (each first column is known as kinestat's)
expect_exit 0 "$KS" -v "$T/v.lua" -e 'corner 3' -e 'mc 20 quantities=roll' -e 'sweep front.N3 z 650 700 25' \
  -e "export sweep $T/c.csv" -e "export sweep $T/c.csv" -e 'sweep ay 0 2 1' -e "export sweep $T/c.csv" \
  -e "export roll $T/c.csv" -e "export springs $T/c.csv" -e "export cg $T/c.csv" -e "export gradient 0 2 1 $T/c.csv" \
  -e "export loads 0 2 1 $T/c.csv" -e "export geometry front $T/c.csv" -e "export travel front -10 10 10 $T/c.csv" \
  -e "export steer -10 10 10 $T/c.csv" -e "export mc $T/c.csv" -e "export roll $T/c.csv"
grep -Eq '^6,3\.052579558,' "$T/c.csv" || fail "the exports over each other: the last is not the roll CSV: $(head -c 200 "$T/c.csv")"
# a device and a FIFO whatever the name; /dev/stdout gets the rows
expect_exit 0 ks -e 'mc 3 quantities=roll rows=/dev/null' -e 'export roll /dev/null'
ks -e 'mc 3 quantities=roll tol=0 rows=/dev/stdout' > "$T/stdout" 2>&1 || fail "rows=/dev/stdout: $(cat "$T/stdout")"
[ "$(grep -c '^[123],3\.05257955' "$T/stdout")" = 3 ] || fail "rows=/dev/stdout: not the three rows of roll 3.0525795...: $(head -c 300 "$T/stdout")"
finish
