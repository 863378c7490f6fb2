-- tests/lua/api.lua - the Lua API (run as kinestat -v vehicles/zhou2020.lua -s FILE):
-- every command is a function of the module returning its record as a
-- table with the JSON's keys; vehicles are objects with every command as a method.
local function near(a, b, tol) return math.abs(a - b) <= (tol or 1e-9) end

-- the module: one function per command of the table (load is the
-- constructor of vehicle objects; run and quit act on the session)
for name in pairs(kinestat.commands) do
  assert(type(kinestat[name]) == "function", "kinestat." .. name .. " is missing")
end
assert(kinestat.commands.corner.usage:match("^corner AY"))
assert(type(kinestat.version) == "string")

-- cornering table: corner 3.0 on the live model, model paper, four springs
local r = kinestat.corner(3.0)
assert(near(r.roll_deg, 3.053, 5e-4), r.roll_deg)
assert(near(r.pitch_deg, 0.005, 5e-4), r.pitch_deg)
assert(r.converged == true)
assert(near(r.cg[2], -47.93, 0.01), r.cg[2])
assert(#r.history == r.iterations + 1)
-- the same record as the JSON: show result returns it again
local again = kinestat.show("result")
assert(again.roll_deg == r.roll_deg)
-- options as a table: model=linkage (cornering table: 2.795)
assert(near(kinestat.corner(3, {model = "linkage"}).roll_deg, 2.795, 5e-4))

-- a record prints as the command's table (the REPL shows kinestat.corner(3) so)
local text = tostring(r)
assert(text:match("roll") and text:match("3%.0526"), text)
assert(getmetatable(r).__tostring and rawget(r, "roll_deg") == r.roll_deg)

-- paper example: the corners' K
local c = kinestat.show("corners").corners
assert(near(c.FL.K, 22.187, 5e-4) and near(c.RL.K, 21.210, 5e-4))
assert(c.FL.rank == 5)

-- vehicle objects: independent of the live model
local path = "vehicles/zhou2020.lua"
local v = kinestat.load(path)
assert(tostring(v):match("^kinestat vehicle: "))
assert(v.file == path and v.name:match("Zhou"))
v:set("front.N3", {1401.5, 420, 700})
local kv = v:show("corners").corners.FL.K
assert(near(kv, 22.721, 5e-4), kv)
assert(near(kinestat.show("corners").corners.FL.K, 22.187, 5e-4), "the live model changed")
assert(near(v:corner(3).roll_deg, 3.0151, 5e-4))
-- copies are independent too; cornering table: the RR spring off gives 5.694 on the paper's vehicle
local w = kinestat.load(path):copy()
w:spring("RR", "off")
assert(near(w:corner(3).roll_deg, 5.694, 5e-4), w:corner(3).roll_deg)
assert(near(kinestat.corner(3).roll_deg, 3.053, 5e-4))
-- kinestat.vehicle() is the live model as an object
local live = kinestat.vehicle()
assert(live.name == v.name)
assert(near(live:corner(3).roll_deg, 3.053, 5e-4))

-- errors are Lua errors with the command's message; the model is unchanged
local ok, msg = pcall(kinestat.set, "front.N99", 1, 2, 3)
assert(not ok and msg:match("unknown hardpoint 'N99'"), msg)
ok, msg = pcall(kinestat.load, "no/such/file.lua")
assert(not ok and msg:match("cannot open"), msg)
ok, msg = pcall(function() return v.nosuchmethod end)
assert(not ok and msg:match("no method 'nosuchmethod'"), msg)
assert(near(kinestat.show("corners").corners.FL.K, 22.187, 5e-4))

-- run and quit are the session's, not a vehicle's
ok, msg = pcall(function() return v.run end)
assert(not ok and msg:match("kinestat%.run"), msg)
ok, msg = pcall(function() return kinestat.vehicle().quit end)
assert(not ok and msg:match("kinestat%.quit"), msg)
ok, msg = pcall(kinestat.quit, "now")
assert(not ok and msg:match("usage: kinestat%.quit%(%)"), msg)

-- kinestat.run(SCRIPT, ARGS...): the run command; the script's words are
-- in its arg, the caller's arg is back afterwards, its errors come back
local script = os.tmpname()
local function write(text) local f = assert(io.open(script, "w")); f:write(text); f:close() end
write([[
ran = { arg[0], arg[1], arg[2], arg[3], n = #arg }
kinestat.spring("RR", "off")
if arg[1] == "fail" then error("the study failed") end
if arg[1] == "deep" then depth = (depth or 0) + 1; kinestat.run(arg[0], "deep") end
]])
local rr = kinestat.run(script, 3.5, { "a", "b" })
assert(rr.ok == true and rr.script == script, tostring(rr))
assert(tostring(rr):match("script"), tostring(rr))
assert(ran[1] == script and ran[2] == "3.5" and ran[3] == "a" and ran[4] == "b" and ran.n == 3)
assert(arg[0]:match("api%.lua$"), "the caller's arg was not restored")
assert(near(kinestat.corner(3).roll_deg, 5.694, 5e-4), "the script did not run on the live model")
kinestat.undo()
ok, msg = pcall(kinestat.run, script, "fail")
assert(not ok and msg:match("the study failed"), msg)
assert(arg[0]:match("api%.lua$"), "the caller's arg was not restored after an error")
kinestat.undo()
-- a script that runs itself stops at 20 levels with a clear error
depth = 0
ok, msg = pcall(kinestat.run, script, "deep")
assert(not ok and msg:match("more than 20 deep"), msg)
assert(depth == 20, depth)
kinestat.spring("RR", "on")
assert(near(kinestat.corner(3).roll_deg, 3.053, 5e-4))
ok, msg = pcall(kinestat.run, script .. ".missing")
assert(not ok and msg:match("cannot open"), msg)
ok, msg = pcall(kinestat.run)
assert(not ok and msg:match("usage: kinestat%.run"), msg)
-- and once the depth is back, it runs again
assert(kinestat.run(script, "x").ok)
kinestat.undo()
os.remove(script)

-- help and select
assert(kinestat.help("corner").usage:match("^corner AY"))
assert(kinestat.select("RL").selected == "RL")

-- the script's arguments
assert(arg[0]:match("api%.lua$"))
print("api: all checks passed")
