-- table4.lua - the paper's Table 4 beside kinestat's live answers.
--
--   kinestat -s scripts/table4.lua [VEHICLE] [AY]
--
-- Zhou, Kim & Choi (2020) print, for AY = 3 m/s^2, the final position of
-- the mass centre and the roll and pitch angles by their method and by
-- Adams/View.  A mirror-symmetric vehicle under a pure roll moment cannot
-- pitch 1.7 deg or sink 40 mm: with four springs the answer is 3.05 deg of
-- roll and no pitch.  The published figures are those of the same vehicle
-- with its rear-right spring carrying no load.
local here = (arg[0]:match("^(.*)/[^/]*$") or ".")
local path = arg[1] or (here .. "/../vehicles/zhou2020.lua")
local ay = tonumber(arg[2] or "3")

local v = kinestat.load(path)

-- the paper's own columns (the PDF lost every minus sign)
local paper = {
  { "paper, Adams/View (Table 4)", 25.32, 85.37, 861.11, 5.51, 1.64 },
  { "paper, proposed method (Table 4)", 26.09, 87.88, 859.87, 5.67, 1.69 },
}

local rows = {}
local function solve(label, model)
  local r = v:corner(ay, { model = model })
  rows[#rows + 1] = { label, r.cg[1], r.cg[2], r.cg[3], r.roll_deg, r.pitch_deg, r.iterations }
  return r
end

local four = solve("kinestat, four springs", "paper")
solve("kinestat, four springs, model linkage", "linkage")
v:spring("RR", "off")
local off = solve("kinestat, RR spring carrying no load", "paper")
v:spring("RR", "on")

print(string.format("Table 4 at AY = %g m/s^2: %s", ay, v.name))
print(string.format("%-40s %9s %9s %9s %9s %9s %6s", "", "CG X mm", "CG Y mm", "CG Z mm", "roll deg", "pitch deg", "iter"))
for _, p in ipairs(paper) do
  print(string.format("%-40s %9.2f %9.2f %9.2f %9.2f %9.2f %6s", p[1], p[2], p[3], p[4], p[5], p[6], "-"))
end
for _, r in ipairs(rows) do
  print(string.format("%-40s %9.2f %9.2f %9.2f %9.3f %9.3f %6d", table.unpack(r)))
end
print()
print("The paper's signs were lost in print; its magnitudes match the vehicle whose")
print(string.format("rear-right spring carries no load: roll %.2f deg vs %.2f, pitch %.2f vs %.2f,",
  off.roll_deg, paper[2][5], math.abs(off.pitch_deg), paper[2][6]))
print(string.format("CG (%.2f, %.2f, %.2f) vs (%.2f, %.2f, %.2f) by the paper's method.",
  math.abs(off.cg[1]), math.abs(off.cg[2]), off.cg[3], paper[2][2], paper[2][3], paper[2][4]))
print(string.format("With all four springs the vehicle rolls %.3f deg and pitches %.3f deg.", four.roll_deg, four.pitch_deg))
