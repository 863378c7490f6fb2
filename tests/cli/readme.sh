# the documentation's examples are real: every fenced block of README.md and
# of man/guide/*.md that starts with "$ kinestat ..." (a batch run: -e or -s)
# is run and must print what the page shows; a line "  ..." ends a shortened
# listing (prefix compared); trailing blanks are not compared (a text chart
# pads its lines).  A block "$ kinestat ..." that this test cannot run (no -e
# or -s, a pipe, a redirection) fails it: no example goes untested.  The
# examples that draw a chart need gnuplot: readme_charts.sh runs them
# (README_CHARTS=1), this test all the others.  (The pipes, the studies shown
# with their file and the refused vehicle file are run by repl_readme.sh; the
# dashboard's screen by tests/pty/workbench.sh.)
. tests/lib.sh
scratch readme
ls man/guide/*.md > "$T/pages" 2>/dev/null || fail "no man/guide/*.md"
ks_lua "${README_CHARTS:-0}" "$T/pages" <<'LUA' || fail "the documentation's examples differ from the program"
local charts = arg[1] == "1"   -- run the chart examples only, or all the others
local pages = { "README.md" }
for l in io.lines(arg[2]) do pages[#pages + 1] = l end
local n, bad, skipped = 0, 0, 0
local function rstrip(s) return (s:gsub("%s+$", "")) end
for _, page in ipairs(pages) do
  local f = assert(io.open(page))
  local text = f:read("a"); f:close()
  local here = 0
  for block in text:gmatch("```[^\n]*\n(.-)```") do
    local cmd, rest = block:match("^%$ (kinestat [^\n]+)\n(.*)$")
    if cmd and not ((cmd:find(" %-e ") or cmd:find(" %-s ")) and not cmd:find("[|>]")) then
      bad = bad + 1
      io.stderr:write(string.format("%s: %s\n  is an example this test cannot run (no -e or -s, or a pipe)\n", page, cmd))
    elseif cmd and (cmd:find("plot ") ~= nil) ~= charts then
      skipped = skipped + 1
    elseif cmd then
      n = n + 1; here = here + 1
      local want = {}
      for l in rest:gmatch("([^\n]*)\n") do want[#want + 1] = l end
      local p = assert(io.popen(os.getenv("KS") .. cmd:sub(#"kinestat" + 1) .. " 2>&1"))
      local got = {}
      for l in p:lines() do got[#got + 1] = l end
      p:close()
      for i, w in ipairs(want) do
        if w == "  ..." then break end
        if rstrip(got[i] or "\0") ~= rstrip(w) then
          bad = bad + 1
          io.stderr:write(string.format("%s: %s\n  line %d: the page says\n    %s\n  the program says\n    %s\n",
            page, cmd, i, w, tostring(got[i])))
          break
        end
      end
    end
  end
  io.stderr:write(string.format("%s: %d examples run\n", page, here))
end
io.stderr:write(string.format("README.md and man/guide: %d examples run (%d by %s)\n", n, skipped,
  charts and "readme.sh" or "readme_charts.sh"))
-- 23 in the README before its chapters moved to man/guide, and the README's
-- first session's three (one of them a chart)
assert(n + skipped >= 26, "too few examples found: " .. n + skipped)
assert(n >= (charts and 1 or 25), "too few examples run: " .. n)
os.exit(bad == 0)
LUA
finish
