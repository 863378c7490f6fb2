-- tests/lua/vehicle_driveline.lua - the vehicle file's load setup through
-- the Lua API: kinestat.load reads brake_bias, drive, drive_front, brakes
-- and gravity, show("vehicle") gives them (with the defaults listed), save
-- then load gives the same vehicle, and a refused file leaves the live
-- model as it was.  (run as kinestat -v vehicles/zhou2020.lua -s FILE)
local function text(p)
  local f = assert(io.open(p)); local s = f:read("a"); f:close(); return s
end
local paper = text("vehicles/zhou2020.lua")
-- the paper's vehicle with the fields after its mass
local function variant(fields)
  local p = os.tmpname()
  local s, n = paper:gsub("\n  mass = 1000,([^\n]*)\n", "\n  mass = 1000,%1\n" .. fields .. "\n", 1)
  assert(n == 1, "no mass line in the paper's vehicle")
  local f = assert(io.open(p, "w")); f:write(s); f:close()
  return p
end
local function setup(v)
  local r = v:show("vehicle")
  return { brake_bias = r.brake_bias, drive = r.drive, drive_front = r.drive_front, front = r.brakes.front,
    rear = r.brakes.rear, gravity = r.gravity, defaults = table.concat(r.defaults, " ") }
end
local function check(got, want, what)
  for k, w in pairs(want) do
    assert(got[k] == w, string.format("%s: %s is %s, want %s", what, k, tostring(got[k]), tostring(w)))
  end
end

-- the live model (the paper's vehicle): every field at its default
local live = kinestat.vehicle()
local paper_setup = setup(live)
check(paper_setup, { brake_bias = 0.6, drive = "rear", drive_front = 0, front = "outboard", rear = "outboard",
  gravity = false, defaults = "brake_bias drive brakes.front brakes.rear gravity" }, "the paper's vehicle")

-- a vehicle that gives each
local file = variant('  brake_bias = 0.58, drive = "all", drive_front = 0.45,\n'
  .. '  brakes = { front = "outboard", rear = "inboard" }, gravity = true,')
local v = kinestat.load(file)
local want = { brake_bias = 0.58, drive = "all", drive_front = 0.45, front = "outboard", rear = "inboard",
  gravity = true, defaults = "brakes.front" }
check(setup(v), want, "the file's setup")

-- save, then load: the same setup, and the same file written again
local saved, again = os.tmpname(), os.tmpname()
v:save(saved)
local back = kinestat.load(saved)
check(setup(back), want, "save then load")
back:save(again)
assert(text(saved) == text(again), "a second save differs")
assert(text(saved):find('\n  drive = "all",\n', 1, true) and text(saved):find('\n  brakes = { rear = "inboard" },\n', 1, true),
  "the saved fields: " .. text(saved):sub(1, 400))

-- a refused file: an error naming the file, the line and the field; the live model as it was
local bad = variant('  gravity = true,\n  drive_front = 0.3,')
local ok, msg = pcall(kinestat.load, bad)
assert(not ok, "drive_front without drive = \"all\" must be refused")
local line = 0
for l in io.lines(bad) do
  line = line + 1
  if l:find("drive_front = 0.3", 1, true) then break end
end
assert(tostring(msg):find(bad .. ":" .. line .. ": vehicle: drive_front: only drive = \"all\"", 1, true), tostring(msg))
check(setup(live), paper_setup, "the live model after a refused load")

for _, p in ipairs({ file, saved, again, bad }) do os.remove(p) end
print("vehicle driveline: all checks passed")
