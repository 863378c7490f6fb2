#!/bin/sh
# tests/cli/defect23_undo_bound.sh - issue 15, defect 23: the undo history
# is bounded by memory (16 MiB of steps: 6114 changes): the change that
# finds it full drops the oldest quarter (1528) and its record says so; the
# steps kept still undo one by one, exactly.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect23
cat > "$T/many.lua" <<'EOS'
local notes = {}
for i = 1, 7000 do
  local r = kinestat.set("front.N3", {1401.5, 420, 600 + i / 100})
  if r.undo_history then notes[#notes + 1] = i .. ": " .. r.undo_history end
end
print("notes " .. #notes)
print(notes[1])
local v = kinestat.show("vehicle")
print("undo " .. v.undo)
-- every kept step undoes, the last one back to z = 600 + 1529 / 100
local n = 0
while pcall(kinestat.undo) do n = n + 1 end
print("undone " .. n)
print(string.format("z %.2f", kinestat.show("hardpoints").hardpoints.FL.N3[3]))
EOS
expect_exit 0 "$KS" -v "$V" -s "$T/many.lua"
expect_out_match '^notes 1$'
expect_out_match '^6115: full: the oldest 1528 changes were dropped \(it holds 6114, 16 MiB\)$'
expect_out_match '^undo 5472$'
expect_out_match '^undone 5472$'
expect_out_match '^z 615\.28$'
finish
