-- tests/lua/api_json.lua - a command's Lua record is the record its JSON
-- shows: the same keys, the same structure, the same numbers (the JSON
-- prints 12 significant digits).  (run as kinestat -v vehicles/zhou2020.lua -s FILE)

-- a small JSON reader, enough for the records
local function decode(s)
  local i = 1
  local function ws() i = s:find("[^ \t\r\n]", i) or #s + 1 end
  local value
  local function str()
    local j, out = i + 1, {}
    while true do
      local c = s:sub(j, j)
      if c == '"' then i = j + 1; return table.concat(out) end
      if c == "\\" then
        local e = s:sub(j + 1, j + 1)
        local map = { n = "\n", t = "\t", r = "\r", b = "\b", f = "\f", ['"'] = '"', ["\\"] = "\\", ["/"] = "/" }
        if e == "u" then out[#out + 1] = utf8.char(tonumber(s:sub(j + 2, j + 5), 16)); j = j + 6
        else out[#out + 1] = map[e]; j = j + 2 end
      else out[#out + 1] = c; j = j + 1 end
    end
  end
  function value()
    ws()
    local c = s:sub(i, i)
    if c == "{" then
      local t = {}; i = i + 1; ws()
      if s:sub(i, i) == "}" then i = i + 1; return t end
      while true do
        ws(); local k = str(); ws(); assert(s:sub(i, i) == ":"); i = i + 1
        t[k] = value(); ws()
        local d = s:sub(i, i); i = i + 1
        if d == "}" then return t end
        assert(d == ",", "bad JSON object at " .. i)
      end
    elseif c == "[" then
      local t = {}; i = i + 1; ws()
      if s:sub(i, i) == "]" then i = i + 1; return t end
      while true do
        t[#t + 1] = value(); ws()
        local d = s:sub(i, i); i = i + 1
        if d == "]" then return t end
        assert(d == ",", "bad JSON array at " .. i)
      end
    elseif c == '"' then return str()
    elseif s:find("^true", i) then i = i + 4; return true
    elseif s:find("^false", i) then i = i + 5; return false
    elseif s:find("^null", i) then i = i + 4; return nil
    else
      local num = s:match("^-?%d+%.?%d*[eE]?[-+]?%d*", i)
      assert(num and #num > 0, "bad JSON value at " .. i .. ": " .. s:sub(i, i + 20))
      i = i + #num
      return tonumber(num)
    end
  end
  return value()
end

local function same(lua, json, path)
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
  local p = assert(io.popen("./kinestat -v " .. veh .. " --json -e '" .. c[1] .. "'"))
  local json = p:read("a")
  assert(p:close(), c[1] .. ": the batch run failed")
  same(c[2](), decode(json), c[1])
end
print("api_json: the Lua records are the JSON records (" .. #cases .. " commands)")
