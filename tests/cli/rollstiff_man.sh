# kinestat-vehicle(5)'s table of the paper's vehicle against the elastic one
# (section Anti-roll bars, tyres and bushings) holds the figures that
# scripts/roll_split.lua prints (man/guide/rollstiff.md's is compared by readme.sh).
. tests/lib.sh
ks_lua <<'LUA' || fail "kinestat-vehicle(5)'s roll-stiffness table differs from scripts/roll_split.lua"
-- the script's rows: "front/springs" -> { "459.2", "459.2" }
local got, axle = {}, ""
local p = assert(io.popen(os.getenv("KS") .. " -s scripts/roll_split.lua"))
for l in p:lines() do
  local a = l:match("^(%a+) axle, N m/deg$")
  if a then axle = a .. "/" end
  local label, x, y = l:match("^%s*(.-)%s%s+(%S+)%s+(%S+)$")
  if label and label ~= "" then got[(l:match("^  ") and axle or "") .. label] = { x, y } end
end
p:close()
local names = { ["roll (deg)"] = "roll (deg)", ["front springs (N m/deg)"] = "front/springs",
  ["front anti\\-roll bar"] = "front/anti-roll bar", ["front tyres, in series"] = "front/tyres, in series",
  ["front roll stiffness"] = "front/roll stiffness", ["rear roll stiffness"] = "rear/roll stiffness",
  ["front share (%)"] = "front share of the stiffness %" }
local f = assert(io.open("man/kinestat-vehicle.5.in")); local text = f:read("a"); f:close()
local sec = assert(text:match("%.SS Anti%-roll bars, tyres and bushings\n(.-)%.S[SH] "), "no such section")
local tab = assert(sec:match("%.nf\n(.-)%.fi"), "no table")
local n = 0
for l in tab:gmatch("([^\n]*)\n") do
  local label, x, y = l:match("^(.-)%s%s+(%S+)%s+(%S+)$")
  if label and names[label] then
    n = n + 1
    local want = assert(got[names[label]], "the script has no row " .. names[label])
    assert(x == want[1] and y == want[2], string.format("%s: kinestat-vehicle(5) says %s %s, the script %s %s", label, x, y,
      want[1], want[2]))
  end
end
assert(n == 7, "7 rows compared, not " .. n)
LUA
finish
