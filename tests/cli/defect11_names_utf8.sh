#!/bin/sh
# tests/cli/defect11_names_utf8.sh - a vehicle's name has no length limit
# (kept whole on load, save and load again, and in the JSON), is UTF-8 text
# (a stray byte or a NUL is refused, naming the file and the byte), and the
# JSON is always valid UTF-8 (a file name that is not is shown with U+FFFD).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect11
need iconv
valid_utf8() { iconv -f UTF-8 -t UTF-8 "$1" > /dev/null 2>&1; }
# 200 two-byte characters: 400 bytes, cut at 127 bytes inside a character before
long=$(awk 'BEGIN { for (i = 0; i < 200; i++) printf "é"; }')
sed -e "s/^  name = \"[^\"]*\"/  name = \"$long\"/" "$V" > "$T/long.lua"
expect_exit 0 "$KS" -v "$T/long.lua" --json -e 'show vehicle' -e "save $T/saved.lua"
out > "$T/json"
valid_utf8 "$T/json" || fail "the JSON is not UTF-8"
expect_out_match "\"name\":\"$long\""
expect_exit 0 "$KS" -v "$T/saved.lua" --json -e 'show vehicle'
expect_out_match "\"name\":\"$long\""
[ "$(grep -c "$long" "$T/saved.lua")" = 1 ] || fail "the saved file does not hold the whole name"
# the name in a vehicle object and in tostring
printf 'local v = kinestat.load(arg[1]); print(#v.name, tostring(v) == "kinestat vehicle: " .. v.name)\n' > "$T/len.lua"
expect_exit 0 "$KS" -s "$T/len.lua" "$T/saved.lua"
expect_out_match '^400	true$'
# 100,000 bytes of name
{ echo 'local n = "n"; for i = 1, 17 do n = n .. n end'; sed -e 's/^  name = "[^"]*"/  name = n/' "$V"; } > "$T/huge.lua"
expect_exit 0 "$KS" -v "$T/huge.lua" -e "save $T/huge2.lua"
printf 'print(#kinestat.load(arg[1]).name)\n' > "$T/hlen.lua"
expect_exit 0 "$KS" -s "$T/hlen.lua" "$T/huge2.lua"
expect_out_match '^131072$'
# not text: refused, naming the file, the line and the byte
sed -e 's/^  name = "[^"]*"/  name = "ab\\255\\254"/' "$V" > "$T/bytes.lua"
expect_exit 1 "$KS" -v "$T/bytes.lua" --json -e 'show vehicle'
expect_err_match "^kinestat: $T/bytes.lua:$(line_of "$T/bytes.lua" '^  name = '): vehicle: name: byte 3 is not UTF-8 text \(a name is text\)$"
sed -e 's/^  name = "[^"]*"/  name = "cut\\0here"/' "$V" > "$T/nul.lua"
expect_exit 1 "$KS" -v "$T/nul.lua" -e 'show vehicle'
expect_err_match "^kinestat: $T/nul.lua:$(line_of "$T/nul.lua" '^  name = '): vehicle: name: byte 4 is a NUL \(a name is text\)$"
# a file name that is not UTF-8: the JSON stays valid
cp "$V" "$T/$(printf 'car\377.lua')"
expect_exit 0 "$KS" -v "$T/$(printf 'car\377.lua')" --json -e 'show vehicle'
out > "$T/json2"
valid_utf8 "$T/json2" || fail "the JSON with a stray byte in the file name is not UTF-8"
expect_out_match 'car\\ufffd\.lua'
finish
