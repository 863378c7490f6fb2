-- tests/lua/api_json.lua - a command's Lua record is the record its JSON
-- shows: the same keys, the same structure, the same numbers (the JSON
-- prints 12 significant digits).  (run as kinestat -v vehicles/zhou2020.lua -s FILE)

local JSON = dofile("tests/json.lua")   -- the tests' one JSON decoder

local function same(lua, json, path)
  if json == JSON.null then
    assert(lua == nil, path .. ": null in the JSON, " .. type(lua) .. " in Lua")
    return
  end
  if type(json) == "number" then
    assert(type(lua) == "number", path .. ": not a number in Lua")
    assert(math.abs(lua - json) <= 1e-10 * math.max(1, math.abs(json)), path .. ": " .. lua .. " vs " .. json)
    return
  end
  assert(type(lua) == type(json), path .. ": " .. type(lua) .. " in Lua, " .. type(json) .. " in the JSON")
  if type(json) == "table" then
    for k, v in pairs(json) do same(lua[k], v, path .. "." .. tostring(k)) end
    for k in pairs(lua) do assert(json[k] ~= nil, path .. "." .. tostring(k) .. " only in Lua") end
  else
    assert(lua == json, path .. ": " .. tostring(lua) .. " vs " .. tostring(json))
  end
end

local veh = "vehicles/zhou2020.lua"
local ks = os.getenv("KS") or "./kinestat"   -- the binary under test (tests/run sets KS)
local cases = {
  { "corner 3.0", function() return kinestat.corner(3.0) end },
  { "corner 3.0 model=linkage", function() return kinestat.corner(3.0, { model = "linkage" }) end },
  { "analyze 3.0", function() return kinestat.analyze(3.0) end },
  { "show corners", function() return kinestat.show("corners") end },
  { "show hardpoints", function() return kinestat.show("hardpoints") end },
  { "show vehicle", function() return kinestat.show("vehicle") end },
  { "help corner", function() return kinestat.help("corner") end },
  { "help", function() return kinestat.help() end },
}
for _, c in ipairs(cases) do
  local p = assert(io.popen(ks .. " -v " .. veh .. " --json -e '" .. c[1] .. "'"))
  local json = p:read("a")
  assert(p:close(), c[1] .. ": the batch run failed")
  same(c[2](), JSON.decode(json), c[1])
end
print("api_json: the Lua records are the JSON records (" .. #cases .. " commands)")
