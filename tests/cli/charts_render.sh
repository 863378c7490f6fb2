# The baseline's curves and the panels as a real gnuplot draws them: an SVG
# of plot travel with a baseline has dashed curves and "camber, baseline" in
# its key (one without a baseline names none); the panels of a text chart of a
# point sweep (its last panel has a second axis, the others none) have their
# frames at the same columns, so that their x axes line up.
. tests/lib.sh
need gnuplot
scratch charts_render
export KINESTAT_INIT=
# a real gnuplot draws them: dashed paths and the key's words in the SVG
expect_exit 0 "$KS" -v "$V" -e baseline -e 'set front.N3 dz=+28' -e "plot travel front -40 40 10 to $T/t.svg"
grep -q 'camber, baseline' "$T/t.svg" || fail "the SVG's key has no 'camber, baseline'"
grep -q 'stroke-dasharray' "$T/t.svg" || fail "the SVG has no dashed curve"
expect_exit 0 "$KS" -v "$V" -e "plot travel front -40 40 10 to $T/u.svg"
grep -q 'baseline' "$T/u.svg" && fail "a chart without a baseline names one"
# a real gnuplot: the panels' frames at the same columns (a point sweep's last
# panel has a second axis, the others none)
expect_exit 0 "$KS" -v "$V" --json -e 'sweep front.N3 z 600 750 10' -e 'plot sweep to terminal size 100x60'
tail -1 /tmp/ks_out.$$ > "$T/sweep.json"
ks_lua "$T/sweep.json" <<'LUA' || fail "the panels' x axes do not line up"
local t = dofile("tests/rows.lua").lines(arg[1])[1].text
local frames = {}
for l in t:gmatch("[^\n]+") do
  local a, b = l:find("%+%-%-%-%-[-+]*%+")
  if a then frames[#frames + 1] = a .. "-" .. b end
end
assert(#frames >= 6, "frames: " .. #frames .. "\n" .. t)
for i = 2, #frames do assert(frames[i] == frames[1], "frame " .. i .. " at " .. frames[i] .. ", the first at " .. frames[1] .. "\n" .. t) end
LUA
finish
