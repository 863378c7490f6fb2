-- tests/json.lua - a small strict JSON decoder for the tests (RFC 8259
-- values; errors on anything else).  Usage: local json = dofile("tests/json.lua")
local M = {}
local function err(s, i, what) error(string.format("JSON error at %d: %s near '%s'", i, what, s:sub(i, i + 10)), 0) end
local function ws(s, i) return s:find("[^ \t\r\n]", i) or #s + 1 end
local value
local function str(s, i)
  local out, j = {}, i + 1
  while true do
    local c = s:sub(j, j)
    if c == "" then err(s, j, "unterminated string") end
    if c == '"' then return table.concat(out), j + 1 end
    if c == "\\" then
      local e = s:sub(j + 1, j + 1)
      local map = { ['"'] = '"', ["\\"] = "\\", ["/"] = "/", b = "\b", f = "\f", n = "\n", r = "\r", t = "\t" }
      if map[e] then out[#out + 1] = map[e]; j = j + 2
      elseif e == "u" then
        local h = s:match("^%x%x%x%x", j + 2)
        if not h then err(s, j, "bad \\u escape") end
        out[#out + 1] = utf8.char(tonumber(h, 16)); j = j + 6
      else err(s, j, "bad escape") end
    elseif c:byte() < 32 then err(s, j, "control character in string")
    else out[#out + 1] = c; j = j + 1 end
  end
end
function value(s, i)
  i = ws(s, i)
  local c = s:sub(i, i)
  if c == "{" then
    local t = {}
    i = ws(s, i + 1)
    if s:sub(i, i) == "}" then return t, i + 1 end
    while true do
      if s:sub(i, i) ~= '"' then err(s, i, "expected a key") end
      local k; k, i = str(s, i)
      i = ws(s, i)
      if s:sub(i, i) ~= ":" then err(s, i, "expected ':'") end
      t[k], i = value(s, i + 1)
      i = ws(s, i)
      local d = s:sub(i, i)
      if d == "}" then return t, i + 1 end
      if d ~= "," then err(s, i, "expected ',' or '}'") end
      i = ws(s, i + 1)
    end
  elseif c == "[" then
    local t, n = {}, 0
    i = ws(s, i + 1)
    if s:sub(i, i) == "]" then return t, i + 1 end
    while true do
      n = n + 1
      t[n], i = value(s, i)
      i = ws(s, i)
      local d = s:sub(i, i)
      if d == "]" then return t, i + 1 end
      if d ~= "," then err(s, i, "expected ',' or ']'") end
      i = i + 1
    end
  elseif c == '"' then return str(s, i)
  elseif s:sub(i, i + 3) == "true" then return true, i + 4
  elseif s:sub(i, i + 4) == "false" then return false, i + 5
  elseif s:sub(i, i + 3) == "null" then return M.null, i + 4
  else
    -- a number as RFC 8259 has it: -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][-+]?[0-9]+)?
    local j = i
    if s:sub(j, j) == "-" then j = j + 1 end
    if s:sub(j, j) == "0" then j = j + 1
    elseif s:find("^[1-9]", j) then j = select(2, s:find("^%d+", j)) + 1
    else err(s, i, "unexpected character") end
    if s:sub(j, j) == "." then
      local _, e = s:find("^%d+", j + 1)
      if not e then err(s, j, "no digit after the decimal point") end
      j = e + 1
    end
    if s:find("^[eE]", j) then
      local _, e = s:find("^[-+]?%d+", j + 1)
      if not e then err(s, j, "no digit in the exponent") end
      j = e + 1
    end
    return tonumber(s:sub(i, j - 1)), j
  end
end
M.null = setmetatable({}, { __tostring = function() return "null" end })
function M.decode(s)
  local v, i = value(s, 1)
  i = ws(s, i)
  if i <= #s then err(s, i, "trailing characters") end
  return v
end
return M
