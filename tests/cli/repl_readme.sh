#!/bin/sh
# tests/cli/repl_readme.sh - the README's workbench section is real: its
# line-mode session from a pipe, its study (the `$ cat FILE` block, then the
# run) and its refused vehicle file print what the README shows.  (The
# dashboard's screen is checked by tests/pty/workbench.sh, its session 5.)  The check runs in
# kinestat's own Lua.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch readme; tmp=$T
cat > "$tmp/check.lua" <<'LUA'
local tmp = arg[1]
local ks = os.getenv("KSABS")   -- the binary under test
local f = assert(io.open("README.md")); local text = f:read("a"); f:close()
local sec = assert(text:match("<!%-%- section: workbench %-%->(.-)<!%-%- section:"), "no workbench section")
local function run(cmd)
  local p = assert(io.popen(cmd .. " 2>&1"))
  local out = {}
  for l in p:lines() do out[#out + 1] = l end
  local _, _, code = p:close()
  return out, code
end
local function lines(s) local t = {}; for l in (s .. "\n"):gmatch("([^\n]*)\n") do t[#t + 1] = l end; return t end
local bad, n = 0, 0
local function compare(cmd, want, got)
  n = n + 1
  for i = 1, math.max(#want, #got) do
    if want[i] ~= got[i] then
      bad = bad + 1
      io.stderr:write(string.format("README: %s\n  line %d: README says\n    %s\n  the program says\n    %s\n",
        cmd, i, tostring(want[i]), tostring(got[i])))
      return
    end
  end
end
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
    -- the evil line as the README shows it, its marker moved into tmp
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
io.stderr:write(string.format("README workbench: %d examples run\n", n))
assert(n >= 3, "too few workbench examples in the README")
os.exit(bad == 0)
LUA
"$KS" -s "$tmp/check.lua" "$tmp" || fail "the README's workbench examples differ from the program"
finish
