#!/bin/sh
# tests/cli/defect23_undo_bound.sh - the undo history is bounded by memory
# (16 MiB of steps: H changes, H from the record's note and from
# man/guide/workbench.md): the change that finds it full drops the oldest
# quarter and its record says so; the steps kept still undo one by one,
# exactly.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect23
H=$(sed -n 's/^The undo history keeps 16 MiB of changes (\([0-9]*\) of them).*/\1/p' man/guide/workbench.md)
[ -n "$H" ] || fail "man/guide/workbench.md does not say how many changes the history keeps"
cat > "$T/many.lua" <<'EOS'
local H = tonumber(arg[1])
local notes = {}
-- H sets fill the history, the next one finds it full, ten more follow
for i = 1, H + 11 do
  local r = kinestat.set("front.N3", {1401.5, 420, 600 + i / 100})
  if kinestat.has(r, "undo_history") then notes[#notes + 1] = i .. ": " .. r.undo_history end
end
print("notes " .. #notes)
print(notes[1])
local v = kinestat.show("vehicle")
print("undo " .. v.undo)
-- every kept step undoes, the last one back to the z before the oldest kept set
local n = 0
while pcall(kinestat.undo) do n = n + 1 end
print("undone " .. n)
print(string.format("z %.2f", kinestat.show("hardpoints").hardpoints.FL.N3[3]))
EOS
expect_exit 0 "$KS" -v "$V" -s "$T/many.lua" "$H"
q=$((H / 4)); kept=$((H - q + 11))
expect_out_match '^notes 1$'
expect_out_match "^$((H + 1)): full: the oldest $q changes were dropped \\(it holds $H, 16 MiB\\)\$"
expect_out_match "^undo $kept\$"
expect_out_match "^undone $kept\$"
expect_out_match "^z $(awk -v q=$q 'BEGIN { printf "%.2f", 600 + q / 100 }')\$"
finish
