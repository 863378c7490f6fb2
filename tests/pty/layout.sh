#!/bin/sh
# tests/pty/layout.sh - the dashboard at 80x24, 100x30 and 200x60
# (and RL's fifteen hardpoints at each): no panel overlaps another, checked
# from the captured screen cell by cell against the rectangles the
# dashboard reports (KINESTAT_LAYOUT): the rectangles are disjoint and on
# the screen, every character of the panel rows lies in a panel, and each
# hardpoints panel holds exactly the selected corner's points with the
# model's coordinates; every hardpoint is on the first page of panels or
# one F2 away; so again with a baseline pinned (the panels' Δ columns); a
# resize while a long run of sweeps goes on redraws at the new size at once.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need tmux
. tests/tmux.sh
# the hardpoints as the model has them, to compare the panels with
"$KS" vehicles/zhou2020.lua --json -e 'show hardpoints' > "$tmp/hp.json"
cat > "$tmp/check.lua" <<'LUA'
-- check.lua SCREEN LAYOUT HP.json CORNER [SEEN]: the screen against the rectangles;
-- the hardpoints seen are added to the file SEEN (name x y z a line)
local screen, layout, hpfile, corner, seen = arg[1], arg[2], arg[3], arg[4], arg[5]
local rows = {}
for l in io.lines(screen) do rows[#rows + 1] = l end
local rects, H, W = {}, nil, nil
for l in io.lines(layout) do
  local name, y, x, h, w = l:match("^(%S+) (%d+) (%d+) (%d+) (%d+)$")
  if name == "screen" then H, W = tonumber(h), tonumber(w)
  elseif name then rects[#rects + 1] = { name = name, y = tonumber(y), x = tonumber(x), h = tonumber(h), w = tonumber(w) } end
end
assert(H and W, "no screen size in the layout")
assert(#rows <= H, "the screen has " .. #rows .. " rows, not " .. H)
local bad = 0
local function fail(...) io.stderr:write(string.format(...), "\n"); bad = bad + 1 end
-- on the screen and disjoint
for i, a in ipairs(rects) do
  if a.y < 0 or a.x < 0 or a.y + a.h > H or a.x + a.w > W then fail("%s (%d %d %d %d) leaves the %dx%d screen", a.name, a.y, a.x, a.h, a.w, W, H) end
  for j = i + 1, #rects do
    local b = rects[j]
    if a.y < b.y + b.h and b.y < a.y + a.h and a.x < b.x + b.w and b.x < a.x + a.w then
      fail("%s (%d %d %d %d) overlaps %s (%d %d %d %d)", a.name, a.y, a.x, a.h, a.w, b.name, b.y, b.x, b.h, b.w)
    end
  end
end
-- cell by cell: every character on a row of the panels lies in a panel
local function owner(y, x)
  for _, r in ipairs(rects) do
    if y >= r.y and y < r.y + r.h and x >= r.x and x < r.x + r.w then return r end
  end
end
local npanels = 0
for _, r in ipairs(rects) do if r.name:match("^panel:") then npanels = npanels + 1 end end
assert(npanels > 0, "no panels at " .. W .. "x" .. H)
for y = 0, #rows - 1 do
  local line = rows[y + 1]
  for x = 0, #line - 1 do
    local ch = line:sub(x + 1, x + 1)
    if ch ~= " " then
      local r = owner(y, x)
      if not r then fail("row %d col %d: '%s' outside every rectangle: %s", y, x, ch, line) break end
    end
  end
end
-- each hardpoints panel: its rows are the corner's points, name alias x y z, as the model has them
local hp = dofile("tests/json.lua").decode(assert(io.open(hpfile)):read("a")).hardpoints[corner]
local out = seen and assert(io.open(seen, "a"))
local function cell(r, y) local l = rows[y + 1] or ""; return l:sub(r.x + 1, r.x + r.w) end
for _, r in ipairs(rects) do
  if r.name:match("^panel:hardpoints") then
    local head = cell(r, r.y)
    if not head:match("^hardpoints ") then fail("the hardpoints panel starts with '%s'", head) end
    for y = r.y + 2, r.y + r.h - 1 do
      local t = cell(r, y)
      if t:match("%S") then
        local name, alias, x, yy, z = t:match("^(%S*)%s+(%S+)%s+(%-?[%d.]+)%s+(%-?[%d.]+)%s+(%-?[%d.]+)")
        if not x then fail("a hardpoints row that is not one: '%s'", t)
        else
          local key = name ~= "" and name or alias
          local p = hp[key]
          if not p then fail("'%s' is no hardpoint of %s", key, corner)
          elseif math.abs(p[1] - tonumber(x)) > 5e-4 or math.abs(p[2] - tonumber(yy)) > 5e-4 or math.abs(p[3] - tonumber(z)) > 5e-4 then
            fail("%s shows %s %s %s, the model has %.3f %.3f %.3f", key, x, yy, z, p[1], p[2], p[3])
          end
          if out then out:write(key, "\n") end
        end
      end
    end
  elseif r.name == "panel:corners" then
    local text = {}
    for y = r.y, r.y + r.h - 1 do text[#text + 1] = cell(r, y) end
    text = table.concat(text, "\n")
    for _, want in ipairs({ "FL +30%.0 +0%.8600 +22%.187", "RR +30%.0 +0%.8408 +21%.210" }) do
      if not text:find(want) then fail("the corners panel lacks /%s/: %s", want, text) end
    end
  end
end
if out then out:close() end
os.exit(bad == 0)
LUA
# check SIZE CORNER: the screen and the layout at their size, the
# hardpoints seen on the first page and (if there is one) after F2
check() {
  : > "$tmp/seen"
  for p in 1 2; do
    screen > "$tmp/screen.txt"
    "$KS" -s "$tmp/check.lua" "$tmp/screen.txt" "$tmp/layout" "$tmp/hp.json" "$2" "$tmp/seen" 2> "$tmp/why" ||
      { fail "$1, $2, page $p: $(cat "$tmp/why")"; sed 's/^/     | /' "$tmp/screen.txt"; }
    pages=$(awk '/^page / { print $3 }' "$tmp/layout")
    [ "$pages" -gt 1 ] || break
    [ $p = 2 ] && break
    keys F2
    wait_in "cat $tmp/layout" "^page 2 $pages\$" "$1: page 2 after F2"
  done
  # every hardpoint of the corner, on the first page or one F2 away
  "$KS" -s /dev/stdin "$tmp/hp.json" "$2" "$tmp/seen" <<'LUA' 2> "$tmp/why" || fail "$1, $2: $(cat "$tmp/why")"
  local hp = dofile("tests/json.lua").decode(assert(io.open(arg[1])):read("a")).hardpoints[arg[2]]
  local seen = {}
  for l in io.lines(arg[3]) do seen[l] = true end
  local missing = {}
  for k, v in pairs(hp) do if type(v) == "table" and not seen[k] then missing[#missing + 1] = k end end
  table.sort(missing)
  if #missing > 0 then error("not on the first two pages: " .. table.concat(missing, " ")) end
LUA
  # back to the first page
  if [ "$pages" -gt 1 ]; then
    # (as many F2 as turn the shown page to the first, then a bounded wait)
    cur=$(awk '/^page / { print $2; exit }' "$tmp/layout")
    n=$(( (pages - ${cur:-1} + 1) % pages ))
    while [ "$n" -gt 0 ]; do keys F2; n=$((n - 1)); done
    wait_in "cat $tmp/layout" '^page 1 ' "the first page of panels again"
  fi
}
# sizes WHAT: at each size, FL and RL selected, checked
sizes() {
  for size in 80x24 100x30 200x60; do
    w=${size%x*}; h=${size#*x}
    T resize-window -t ks -x "$w" -y "$h"
    wait_for "\\| ${w}x${h} \\|" "the status bar at $size"
    wait_in "cat $tmp/layout" "^screen 0 0 $h $w\$" "the layout at $size"
    keys 'select FL' Enter
    wait_for 'hardpoints corner FL' "FL selected at $size"
    check "$size$1" FL
    keys 'select RL' Enter
    wait_for 'hardpoints corner RL' "RL selected at $size"
    check "$size$1" RL
  done
}
start layout KINESTAT_LAYOUT="$tmp/layout"
wait_for 'kinestat> *$' "the prompt"
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner"
sizes ""
# with a baseline, the Δ columns (moved, dK, the geometry's, the roll
# stiffness's, the wheel loads'): the baseline the moved design, the model
# the paper's again (its K as check.lua wants them)
keys 'set front.N3 dz=+28' Enter
wait_for 'changed: set front\.N3' "the move"
keys 'baseline' Enter
wait_for 'baseline pinned \|' "the baseline"
keys 'undo' Enter
wait_for '^done: undo' "the undo"
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner after the undo"
wait_for 'FL +30\.0 +0\.8600 +22\.187 +-0\.534' "FL's dK -0.534"
sizes " (baseline)"
# at 200 columns every panel is on one page, the width used
grep -q '^page 1 1$' "$tmp/layout" || fail "200x60: more than one page: $(cat "$tmp/layout")"
awk '/^panel:/ { if ($3 + $5 > m) m = $3 + $5 } END { exit !(m >= 190) }' "$tmp/layout" || fail "200x60: the panels leave the right of the screen empty: $(cat "$tmp/layout")"
# a terminal too small: one line saying what the dashboard needs
T resize-window -t ks -x 30 -y 6
wait_for '^too small: kinestat needs 40x8 *$' "the one line of a tiny terminal"
T resize-window -t ks -x 100 -y 30
wait_for '\| 100x30 \|' "the status bar again"
# a chart in the terminal is sized to the output panel: as wide as the screen,
# as tall as the panel less the echo's row; where that is under 20 rows, as
# tall as the panel zoomed (F3: 30 - 5 rows, less the echo)
keys 'corner 3' Enter
wait_for '^done: corner 3' "the corner at 100x30"
keys 'plot roll to terminal' Enter
wait_for '^done: plot roll to terminal' "the terminal chart"
rows=$(awk '/^output / { r = $4 - 2; print (r >= 20 ? r : 30 - 6) }' "$tmp/layout")
wait_for "^size \\(characters\\) +100 +$rows\$" "a chart of 100 x $rows characters (the output panel's, zoomed)"
# a resize while a long run of sweeps goes on: redrawn at once, at the new size
keys 'for i = 1, 100000 do kinestat.sweep("ay", 0, 7, 0.001) end' Enter
wait_for 'kinestat> for i = 1, 100000 do' "the long run"
T resize-window -t ks -x 80 -y 24
wait_for '\| 80x24 \|' "the status bar at 80x24 while the sweeps run"
wait_in "cat $tmp/layout" '^screen 0 0 24 80$' "the layout at 80x24 while the sweeps run"
grep -q 'Lua: done' "$tmp/screen" && fail "the long run ended before the resize was seen"
screen > "$tmp/screen.txt"
"$KS" -s "$tmp/check.lua" "$tmp/screen.txt" "$tmp/layout" "$tmp/hp.json" RL 2> "$tmp/why" ||
  { fail "80x24 during the sweeps: $(cat "$tmp/why")"; sed 's/^/     | /' "$tmp/screen.txt"; }
keys C-c
wait_for 'interrupted' "Ctrl-C stops the run"
wait_cmdline '^kinestat> *$'
keys 'quit' Enter
ended layout 0
[ "$fails" = 0 ] && echo "pty layout: all checks passed"
[ "$fails" = 0 ]
