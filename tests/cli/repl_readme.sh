#!/bin/sh
# tests/cli/repl_readme.sh - the workbench's examples in README.md and
# man/guide/*.md (the workbench chapter's) are real: a line-mode session from
# a pipe, a study (the `$ cat FILE` block, then the run) and a refused
# vehicle file print what the page shows.  (The dashboard's screen is
# checked by tests/pty/workbench.sh, its session 5; the batch runs by
# readme.sh.)  The check runs in kinestat's own Lua.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch readme; tmp=$T
cat > "$tmp/check.lua" <<'LUA'
local tmp = arg[1]
local ks = os.getenv("KSABS")   -- the binary under test
local pages = { "README.md" }
for l in io.lines(arg[2]) do pages[#pages + 1] = l end
local function run(cmd)
  local p = assert(io.popen(cmd .. " 2>&1"))
  local out = {}
  for l in p:lines() do out[#out + 1] = l end
  local _, _, code = p:close()
  return out, code
end
local function lines(s) local t = {}; for l in (s .. "\n"):gmatch("([^\n]*)\n") do t[#t + 1] = l end; return t end
local bad, n, page = 0, 0, nil
local function compare(cmd, want, got)
  n = n + 1
  for i = 1, math.max(#want, #got) do
    if want[i] ~= got[i] then
      bad = bad + 1
      io.stderr:write(string.format("%s: %s\n  line %d: the page says\n    %s\n  the program says\n    %s\n",
        page, cmd, i, tostring(want[i]), tostring(got[i])))
      return
    end
  end
end
for _, p in ipairs(pages) do
page = p
local f = assert(io.open(page)); local sec = f:read("a"); f:close()
for block in sec:gmatch("```text\n(.-)```") do
  local t = lines(block:gsub("\n$", ""))
  if t[1]:match("^%$ printf .*| kinestat ") then
    local cmd = t[1]:sub(3):gsub("| kinestat ", "| " .. ks .. " ")
    compare(t[1], { table.unpack(t, 2) }, run(cmd))
  elseif t[1]:match("^%$ cat [%w_]+%.lua$") then
    local name = t[1]:match("^%$ cat (%S+)")
    local i, body = 2, {}
    while t[i] and not t[i]:match("^%$ ") do body[#body + 1] = t[i]; i = i + 1 end
    local f = assert(io.open(tmp .. "/" .. name, "w")); f:write(table.concat(body, "\n"), "\n"); f:close()
    local cmd = t[i]:sub(3):gsub("^kinestat ", ks .. " "):gsub(" " .. name:gsub("%.", "%%.") .. "$", " " .. tmp .. "/" .. name)
    compare(t[i], { table.unpack(t, i + 1) }, run(cmd))
  elseif t[1]:match("^%$ head %-1 evil%.lua$") then
    -- the evil line as the page shows it, its marker moved into tmp
    local marker = assert(t[2]:match("touch (%S+)'"), "no marker in the evil line")
    local line = t[2]:gsub(marker:gsub("%p", "%%%0"), tmp .. "/marker")
    local f = assert(io.open(tmp .. "/evil.lua", "w"))
    local v = assert(io.open("vehicles/zhou2020.lua")):read("a")
    f:write(line, "\n", v); f:close()
    local got, code = run("cd " .. tmp .. " && " .. t[3]:sub(3):gsub("^kinestat ", ks .. " "))
    compare(t[3], { table.unpack(t, 4) }, got)
    assert(code == 1, "the evil vehicle file: exit status " .. tostring(code))
    assert(not io.open(tmp .. "/marker"), "the evil vehicle file created its marker")
  end
end
end
io.stderr:write(string.format("README.md and man/guide, the workbench's: %d examples run\n", n))
assert(n >= 3, "too few workbench examples in README.md and man/guide")
os.exit(bad == 0)
LUA
ls man/guide/*.md > "$tmp/pages" || fail "no man/guide/*.md"
"$KS" -s "$tmp/check.lua" "$tmp" "$tmp/pages" || fail "the workbench's examples in README.md and man/guide differ from the program"
finish
