-- roll_split.lua - the paper's vehicle against the same vehicle as a real
-- car has it (a front anti-roll bar, tyres of 150 N/mm, bushings): roll
-- and the roll-stiffness split at one AY, in one table.
--
--   kinestat -s scripts/roll_split.lua [AY] [VEHICLE...]
--
-- Each column is one vehicle file (vehicles/zhou2020.lua and
-- vehicles/elastic_zhou2020.lua unless given), its figures those of
-- `corner AY check` (model paper): the roll of the paper's procedure and of
-- the exact check, and each axle's roll stiffness split into the springs,
-- the bar and the tyres in series.
local here = (arg[0]:match("^(.*)/[^/]*$") or ".")
local ay = tonumber(arg[1] or "3")
local files = { table.unpack(arg, 2) }
if #files == 0 then
  files = { here .. "/../vehicles/zhou2020.lua", here .. "/../vehicles/elastic_zhou2020.lua" }
end

local cols = {}
for i, f in ipairs(files) do
  cols[i] = { name = f:match("([^/]*)$"), r = kinestat.load(f):corner(ay, "check") }
end

-- a number, or the words a record gives where a quantity does not apply
local function cell(x, fmt, none)
  if x == nil then return none end
  return string.format(fmt, x)
end
local function row(label, get, fmt, none)
  local line = string.format("%-31s", label)
  for _, c in ipairs(cols) do line = line .. string.format(" %21s", cell(get(c.r), fmt, none or "-")) end
  print(line)
end

print(string.format("Roll and roll stiffness at AY = %g m/s^2 (corner, model paper)", ay))
do
  local line = string.format("%-31s", "")
  for _, c in ipairs(cols) do line = line .. string.format(" %21s", c.name) end
  print(line)
end
row("roll (deg)", function(r) return r.roll_deg end, "%.4f")
row("roll, exact check (deg)", function(r) return r.check.roll_deg end, "%.4f")
row("roll gradient (deg/g)", function(r) return r.roll_gradient_deg_per_g end, "%.3f")
for _, a in ipairs({ "front", "rear" }) do
  local function ax(key) return function(r) return r.axles[a][key] end end
  print(a .. " axle, N m/deg")
  row("  springs", ax("springs_Nm_per_deg"), "%.1f")
  row("  anti-roll bar", ax("bar_Nm_per_deg"), "%.1f")
  row("  tyres, in series", ax("tyres_Nm_per_deg"), "%.1f", "rigid")
  row("  roll stiffness", ax("roll_stiffness_Nm_per_deg"), "%.1f")
  row("  load transfer (N)", ax("load_transfer_N"), "%.1f")
end
row("front share of the stiffness %", function(r) return r.front_share_pct end, "%.1f")
