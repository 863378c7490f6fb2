# the README's examples are real: every fenced block that starts with
# "$ kinestat ..." (a batch run: -e or -s) is run and must print what the
# README shows; a line "  ..." ends a shortened listing (prefix compared)
. tests/lib.sh
ks_lua <<'LUA' || fail "README examples differ from the program"
local f = assert(io.open("README.md"))
local text = f:read("a"); f:close()
local n, bad = 0, 0
for block in text:gmatch("```[^\n]*\n(.-)```") do
  local cmd, rest = block:match("^%$ (kinestat [^\n]+)\n(.*)$")
  if cmd and (cmd:find(" %-e ") or cmd:find(" %-s ")) and not cmd:find("[|>]") then
    n = n + 1
    local want = {}
    for l in rest:gmatch("([^\n]*)\n") do want[#want + 1] = l end
    local p = assert(io.popen(os.getenv("KS") .. cmd:sub(#"kinestat" + 1) .. " 2>&1"))
    local got = {}
    for l in p:lines() do got[#got + 1] = l end
    p:close()
    for i, w in ipairs(want) do
      if w == "  ..." then break end
      if got[i] ~= w then
        bad = bad + 1
        io.stderr:write(string.format("README: %s\n  line %d: README says\n    %s\n  the program says\n    %s\n", cmd, i, w, tostring(got[i])))
        break
      end
    end
  end
end
io.stderr:write(string.format("README: %d examples run\n", n))
assert(n >= 3, "too few README examples found")
os.exit(bad == 0)
LUA
finish
