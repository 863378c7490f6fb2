#!/bin/sh
# tests/cli/guide_snippets.sh - the guide's pieces of vehicle and design files
# are real: man/guide/macpherson.md's `front = macpherson { ... }` is the
# front of vehicles/macpherson.lua, field for field; man/guide/rollstiff.md's
# bar, tyre and bushing words are the front of vehicles/elastic_zhou2020.lua;
# man/guide/studies.md's design file, run by `doe FILE.lua`, gives the
# variants the chapter shows for the same doe on the command line (which
# readme.sh runs).  The files are read as plain Lua (the constructors taken
# as the identity), apart from kinestat's loader.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch guide_snippets
ks_lua "$T" <<'LUA' || fail "a piece of a vehicle or design file in man/guide differs from what it shows"
local tmp = arg[1]
local function text(p) local f = assert(io.open(p)); local s = f:read("a"); f:close(); return s end
local function lua_blocks(p)
  local t = {}
  for b in text(p):gmatch("```lua\n(.-)```") do t[#t + 1] = b end
  return t
end
local function id(t) return t end
local env = { vehicle = id, double_wishbone = id, multilink = id, macpherson = id, math = math }
local function as_lua(src, name) return assert(load(src, name, "t", env))() end
-- a is b, or a table whose every field is b's (a piece may leave out a
-- field whose default the file spells, as link_on = "carrier")
local function same(a, b)
  if type(a) ~= type(b) then return false end
  if type(a) ~= "table" then return a == b end
  for k, v in pairs(a) do if not same(v, b[k]) then return false end end
  return true
end
local bad = 0
local function check(ok, msg) if not ok then bad = bad + 1; io.stderr:write(msg, "\n") end end
-- every field the piece gives is the file's, and it gives n fields at least
local function fields_of(piece, file, what, n)
  local k = 0
  for key, v in pairs(piece) do
    k = k + 1
    check(same(v, file[key]), string.format("%s: %s differs from the file's", what, key))
  end
  check(k >= n, string.format("%s: %d fields, not %d", what, k, n))
end

-- the page's lua block that starts with START, read as the fields of a
-- table, against the front of the vehicle file FILE (KEY: the block's own
-- table, or nil for the block's fields themselves); N fields at least
local function piece(page, start, key, file, n)
  local blk
  for _, b in ipairs(lua_blocks(page)) do
    if b:sub(1, #start) == start then blk = b end
  end
  check(blk, page .. ": no block '" .. start .. "'")
  if not blk then return end
  local t = as_lua("return { " .. blk .. " }", page)
  fields_of(key and t[key] or t, assert(loadfile(file, "t", env))().front, page .. " against " .. file .. "'s front", n)
end
piece("man/guide/macpherson.md", "front = macpherson {", "front", "vehicles/macpherson.lua", 10)
piece("man/guide/rollstiff.md", "antiroll_bar = ", nil, "vehicles/elastic_zhou2020.lua", 3)

-- the design file, and the chapter's doe on the command line
local studies = text("man/guide/studies.md")
local design
for _, b in ipairs(lua_blocks("man/guide/studies.md")) do
  if b:match("^return {") and b:match("factors") then design = b end
end
local cmd, shown = studies:match("```\n%$ kinestat (%-v vehicles/zhou2020%.lua %-e 'doe [^'\n]*')\n(.-)```")
check(design, "man/guide/studies.md: no design file (a lua block 'return { factors = ...')")
check(cmd, "man/guide/studies.md: no doe run on the command line")
if design and cmd then
  local f = assert(io.open(tmp .. "/design.lua", "w")); f:write(design); f:close()
  local function variants(s)
    local t = {}
    for l in (s:match("\nvariants\n(.-)\n  %.%.%.") or s:match("\nvariants\n(.-)\n%S") or ""):gmatch("[^\n]+") do
      t[#t + 1] = l
    end
    return t
  end
  local want = variants("\n" .. shown)
  local p = assert(io.popen(os.getenv("KS") .. " -v vehicles/zhou2020.lua -e 'doe " .. tmp .. "/design.lua' 2>&1"))
  local got = variants("\n" .. p:read("a")); p:close()
  check(#want >= 3, "studies.md's doe shows " .. #want .. " lines of variants")
  for i = 1, #want do
    check(got[i] == want[i], string.format("doe FILE.lua: line %d of the variants is\n  %s\nnot as shown\n  %s",
      i, tostring(got[i]), want[i]))
  end
end
os.exit(bad == 0)
LUA
finish
