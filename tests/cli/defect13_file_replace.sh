#!/bin/sh
# tests/cli/defect13_file_replace.sh - save, export and plot to FILE refuse
# a read-only file (even as root) and a file whose owner the new file cannot
# keep (another user's, in a directory anyone may write), leaving it as it
# was; a name of 250-255 bytes works (the new file beside it has a short
# name); a newline in a chart's file name leaves no stray file (gnuplot
# never sees the name).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need gnuplot setpriv
scratch defect13
# read-only
printf 'old\n' > "$T/ro.lua"; cp "$T/ro.lua" "$T/ro.csv"; chmod 444 "$T/ro.lua" "$T/ro.csv"
expect_exit 1 "$KS" -v "$V" -e "save $T/ro.lua"
expect_err_match "^kinestat: save: cannot write '$T/ro.lua': it is read-only \(mode 0444; nothing was written\)$"
expect_exit 1 "$KS" -v "$V" -e 'corner 3' -e "export roll $T/ro.csv"
expect_err_match "^kinestat: export: cannot write '$T/ro.csv': it is read-only"
[ "$(cat "$T/ro.lua")$(cat "$T/ro.csv")" = "oldold" ] && [ "$(mode "$T/ro.lua")" = 444 ] || fail "the read-only files changed"
if true; then  # (gnuplot: need above)
  cp "$T/ro.lua" "$T/ro.png"; chmod 444 "$T/ro.png"
  expect_exit 1 "$KS" -v "$V" -e 'corner 3' -e "plot roll to $T/ro.png"
  expect_err_match "^kinestat: plot: cannot write '$T/ro.png': (it is read-only|Permission denied)"
  [ "$(cat "$T/ro.png")" = old ] || fail "plot replaced a read-only chart"
fi
# names of 250 to 255 bytes
for n in 250 254 255; do
  f=$(awk -v n=$n 'BEGIN { s = ""; while (length(s) < n - 4) s = s "x"; print s ".lua" }')
  expect_exit 0 "$KS" -v "$V" -e "save $T/$f"
  [ -s "$T/$f" ] || fail "a name of $n bytes was not saved: $(err)"
  rm -f "$T/$f"
done
# a newline in a chart's name: that very name, nothing else
if true; then  # (gnuplot: need above)
  nl="$T/a
b.png"
  expect_exit 0 "$KS" -v "$V" -e 'corner 3' -e "plot roll to \"$nl\""
  [ -s "$nl" ] || fail "the chart with a newline in its name is missing"
  [ -e "$T/ab.png" ] && fail "a stray file ab.png"
  [ "$(ls -A "$T" | grep -c '^\.kinestat\.')" = 0 ] || fail "a temporary file was left: $(ls -A "$T")"
fi
# another user's file in a directory anyone may write: as root, run as nobody
if [ "$(id -u)" = 0 ]; then  # (setpriv: need above)
  mkdir "$T/shared"; chmod 777 "$T/shared"
  printf 'root\047s\n' > "$T/shared/car.lua"; chmod 666 "$T/shared/car.lua"
  cp "$V" "$T/shared/v.lua"; chmod 644 "$T/shared/v.lua"
  chmod 755 "$T"
  expect_exit 1 setpriv --reuid=65534 --regid=65534 --clear-groups "$KSABS" -v "$T/shared/v.lua" -e "save $T/shared/car.lua"
  expect_err_match "^kinestat: save: cannot write '$T/shared/car.lua': it belongs to user 0, group 0, which the new file cannot keep \(nothing was written\)$"
  [ "$(stat -c %u "$T/shared/car.lua")" = 0 ] && [ "$(cat "$T/shared/car.lua")" = "root's" ] || fail "another user's file was replaced"
  [ "$(ls -A "$T/shared" | grep -c '^\.kinestat\.')" = 0 ] || fail "a temporary file was left: $(ls -A "$T/shared")"
  # as root the owner is kept
  chown 65534:65534 "$T/shared/car.lua"
  expect_exit 0 "$KS" -v "$V" -e "save $T/shared/car.lua force"   # (force: car.lua is no vehicle file, which save would otherwise refuse to overwrite)
  [ "$(stat -c %u:%g "$T/shared/car.lua")" = 65534:65534 ] || fail "root's save changed the owner"
else
  echo "(the case of another user's file needs root and setpriv: not run)"
fi
finish
