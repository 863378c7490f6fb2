-- table6.lua - the paper's Table 6 (the strut mounts of the stiffest virtual
-- springs, eq. 36) and the roll and pitch reductions that follow, the
-- paper's printed figures beside kinestat's live ones.
--
--   kinestat -s scripts/table6.lua [VEHICLE]
--
-- VEHICLE defaults to vehicles/zhou2020.lua beside this script's folder.
-- The paper's text lost every minus sign: its figures are printed as they
-- stand, kinestat's with their signs.

local here = (arg and arg[0] or ""):match("^(.*)/[^/]*$") or "."
local path = arg and arg[1] or (here .. "/../vehicles/zhou2020.lua")
local v = kinestat.load(path)
local AY = 3.0

local paper = {
  front = { N1 = { 1490, 625.36, 205 }, N3 = { 1509.42, 570, 822 }, K0 = 22.19, K = 29.19, gain = 31.55 },
  rear = { N1 = { -1406.2, 678.7, 211 }, N3 = { -1605.1, 615, 933 }, K0 = 21.21, K = 32.87, gain = 54.97 },
  -- Table 4 and Figure 17: RR spring carrying no load
  roll0 = 5.67, pitch0 = 1.69, roll = 4.35, pitch = 1.21,
  roll_red = 23.28, pitch_red = 28.40,
  cg0 = { 26.09, 87.88, 859.87 }, cg = { 18.62, 67.59, 867.78 },
}

local function pt(p, fmt)
  fmt = fmt or "%.2f"
  return "(" .. string.format(fmt, p[1]) .. ", " .. string.format(fmt, p[2]) .. ", " ..
    string.format(fmt, p[3]) .. ")"
end
local function pp(p) return pt(p, "%g") end
local function row(name, a, b) print(string.format("  %-30s %-28s %s", name, a, b)) end
local function pct(before, after) return 100 * (before - after) / before end

-- before: four springs, and the paper's case with the RR spring off
local c4 = v:corner(AY)
v:spring("RR", "off")
local cRR = v:corner(AY)
v:undo()

-- Table 6: each axle's optimum, applied to the model
local opt = { front = v:opt("strut", "front", "apply"), rear = v:opt("strut", "rear", "apply") }
local o4 = v:corner(AY)
v:spring("RR", "off")
local oRR = v:corner(AY)
v:undo()

print("Table 6 - optimal strut mounts, max K (eq. 36), left side (the right mirrors y)")
row("", "paper (signs lost)", "kinestat")
for _, axle in ipairs({ "front", "rear" }) do
  local p, o = paper[axle], opt[axle]
  row(axle .. " N1 (mm)", pp(p.N1), pt(o.N1))
  row(axle .. " N3 (mm)", pp(p.N3), pt(o.N3))
  row(axle .. " K before (N/mm)", string.format("%.2f", p.K0), string.format("%.3f", o.K_before))
  row(axle .. " K after (N/mm)", string.format("%.2f", p.K), string.format("%.3f", o.K_after))
  row(axle .. " gain", string.format("+%.2f %%", p.gain),
    string.format("%+.2f %% (from K to 2 decimals: %+.2f %%)", o.gain_pct,
      100 * (tonumber(string.format("%.2f", o.K_after)) / tonumber(string.format("%.2f", o.K_before)) - 1)))
  row(axle .. " evaluations", "(fmincon)", string.format("%d", o.evaluations))
end

print("")
print(string.format("Cornering at AY = %g m/s^2 (model paper), RR spring off as in the paper's Table 4", AY))
row("", "paper (signs lost)", "kinestat")
row("roll before (deg)", string.format("%.2f", paper.roll0), string.format("%.3f", cRR.roll_deg))
row("roll with the optimum (deg)", string.format("%.2f", paper.roll), string.format("%.3f", oRR.roll_deg))
row("roll reduction", string.format("%.2f %%", paper.roll_red),
  string.format("%.2f %%", pct(cRR.roll_deg, oRR.roll_deg)))
row("pitch before (deg)", string.format("%.2f", paper.pitch0), string.format("%.3f", cRR.pitch_deg))
row("pitch with the optimum (deg)", string.format("%.2f", paper.pitch), string.format("%.3f", oRR.pitch_deg))
row("pitch reduction", string.format("%.2f %%", paper.pitch_red),
  string.format("%.2f %%", pct(cRR.pitch_deg, oRR.pitch_deg)))
row("CG before (mm)", pp(paper.cg0), pt(cRR.cg))
row("CG with the optimum (mm)", pp(paper.cg), pt(oRR.cg))

print("")
print(string.format("Cornering at AY = %g m/s^2 (model paper), all four springs (the correct default)", AY))
row("roll before -> after (deg)", "", string.format("%.3f -> %.3f (-%.2f %%)", c4.roll_deg, o4.roll_deg,
  pct(c4.roll_deg, o4.roll_deg)))
row("pitch before -> after (deg)", "", string.format("%.3f -> %.3f", c4.pitch_deg, o4.pitch_deg))
print("")
print("The paper's reductions are those of its own rounded angles (5.67 -> 4.35, 1.69 -> 1.21);")
print("its gains are those of K to two decimals (29.19/22.19, 32.87/21.21).")
