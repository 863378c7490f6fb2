# Charts a person wants to look at: plot geometry view=3d|front|side|top,
# with the wheels (a circle of the tyre radius about each wheel centre) and the
# body's outline; an S_H axis far from the car is an arrow from the contact
# point towards it (the paper's FL axis runs 3473.92 mm from P); the keys
# outside the curves; a series of small range beside a large one on its own
# axis (the pitch beside the roll), so that a change of 3.17 -> 2.95 deg fills
# its axis; titles broken to the chart's width; `to window` without a display
# says where the chart went instead and why.  A stand-in gnuplot keeps the
# script: this needs no gnuplot.
. tests/lib.sh
scratch charts
export KINESTAT_INIT=
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF2
#!/bin/sh
cat > "$T/script.\$\$"
cp "$T/script.\$\$" "$T/script"
echo "kinestat-terminal: dumb" >&2
echo "a text chart"
EOF2
chmod +x "$T/bin/gnuplot"
fake() { env -u DISPLAY -u WAYLAND_DISPLAY PATH="$T/bin:$PATH" "$@"; }
for v in 3d front side top; do
  expect_exit 0 fake "$KS" "$V" -e "plot geometry view=$v to terminal size 100x40"
  expect_out_match "^view +$v$"
  cp "$T/script" "$T/$v.gp"
done
grep -q '^set view 62, 32, 1.3$' "$T/3d.gp" || fail "3d: the oblique view"
grep -q '^set view 90, 90, 1.3$' "$T/front.gp" || fail "front: seen along X"
grep -q '^set view 90, 0, 1.3$' "$T/side.gp" || fail "side: seen along Y"
grep -q '^set view 0, 0, 1.3$' "$T/top.gp" || fail "top: seen from above"
grep -q "title 'wheels'" "$T/3d.gp" && grep -q "title 'body'" "$T/3d.gp" || fail "no wheels or body in the key"
grep -q 'set key inside' "$T/3d.gp" && fail "the key inside the curves"
# a word of another form is refused, with what applies
expect_exit 1 "$KS" "$V" -e 'plot geometry view=back'
expect_err_match "plot geometry: unknown view 'back' \(accepted: 3d, front, side, top\)"
expect_exit 1 "$KS" "$V" -e "export geometry view=front $T/g.csv"
expect_err_match "export geometry: unknown option 'view=front'"
expect_exit 1 "$KS" "$V" -e 'plot roll view=front'
expect_err_match "plot roll: unknown option 'view=front' \(accepted: to, size\)"
# the rows: wheels of radius 300 about W (1360, 770, 300), the body's 12 edges, the FL arrow
PATH="$T/bin:$PATH" "$KS" "$V" --json -e 'plot geometry to terminal' > "$T/geo.json"
"$KS" -s /dev/stdin "$T/geo.json" <<'LUA' || fail "the geometry rows"
local j = dofile("tests/json.lua").decode(assert(io.open(arg[1])):read("a"))
local wheel, body, arrow = 0, 0, {}
for _, r in ipairs(j.rows) do
  if r.element == "wheels" and r.corner == "FL" then
    wheel = wheel + 1
    local d = math.sqrt((r.x_mm - 1360) ^ 2 + (r.y_mm - 770) ^ 2 + (r.z_mm - 300) ^ 2)
    assert(math.abs(d - 300) < 1e-6 and math.abs(r.y_mm - 770) < 1e-9, "FL wheel point off its circle")
  elseif r.element == "body" then body = body + 1
  elseif r.element == "S_H directions" then arrow[#arrow + 1] = r end
end
assert(wheel == 37 and body == 24, "wheel " .. wheel .. ", body " .. body)
assert(math.abs(j.screw_axes.FL.distance_P - 3473.92) < 0.01, "FL axis distance")
assert(math.abs(j.screw_axes.FL.pitch - 1071.08) < 0.01, "FL pitch")
LUA
expect_exit 0 fake "$KS" "$V" -e 'plot geometry FL to terminal'
grep -q 'with vectors head filled' "$T/script" || fail "one corner: its far S_H axis is no arrow"
grep -q "FL S_H 3.47 m" "$T/script" || fail "the arrow's label says how far the axis is"
# the pitch of this sweep is 0 to rounding (|pitch| < 1e-15 deg): it stays
# on the roll's axis (an axis of its own would be scaled to nothing), each
# axis autoscaled
expect_exit 0 fake "$KS" "$V" -e 'sweep front.N3 z 600 750 10' -e 'plot sweep to terminal size 80x40'
grep -q 'using 1:7 with' "$T/script" || fail "the pitch (0) is not on the first axis: $(grep using "$T/script")"
grep -q 'x1y2' "$T/script" && fail "a second axis: $(grep x1y2 "$T/script")"
grep -Eq 'using 1:6 with' "$T/script" || fail "the roll is not on the first axis"
grep -Eq '^set [xy]range|^set y2range' "$T/script" && fail "a fixed range: $(grep range "$T/script")"
# plot cg: the height on a panel of its own, and then the second axis
# (in the terminal each key entry gives its unit: a text chart has no vertical axis title)
# decided anew on the first: CG y (tens of mm) keeps its axis, CG x
# (hundredths) goes on the second; none of the first panel's on the right
# because the height, gone, was the largest
expect_exit 0 fake "$KS" "$V" -e 'corner 3' -e 'plot cg to terminal size 80x40'
grep -Eq "using 1:2 axes x1y2 with .*CG x \(mm, right axis\)" "$T/script" || fail "plot cg: CG x is not on the second axis: $(grep using "$T/script")"
grep -Eq "using 1:3 with .*title 'CG y \(mm\)'" "$T/script" || fail "plot cg: CG y is not on the first axis: $(grep using "$T/script")"
grep -Eq "using 1:4 with .*title 'CG height z \(mm\)'" "$T/script" || fail "plot cg: the height: $(grep using "$T/script")"
# a text chart's key below it, without a box (its frame ran over the x axis's labels), its
# entries two columns apart (a note ran into the sample before it)
grep -q '^set key below center horizontal nobox width 2$' "$T/script" || fail "plot cg: the key: $(grep 'set key' "$T/script")"
# titles broken to the width: a 60-column chart has its key below the plot
# (beside it, it would take the plot's room) and its title (the vehicle's name first) in rows of
# at most 54
expect_exit 0 fake "$KS" "$V" -e 'corner 3' -e 'plot roll to terminal size 60x20'
grep -q "^set title 'Zhou, Kim & Choi 2020, Tables 1-3: roll and pitch' . \"\\\\n\" . " "$T/script" || fail "the title is not broken: $(grep title "$T/script" | head -2)"
grep -q '^set key below' "$T/script" || fail "a 60-column chart's key is not below it: $(grep 'set key' "$T/script")"
[ "$(out | grep -c '^abscissa')" = 1 ] || fail "plot roll's table says its abscissa more than once: $(out | grep '^abscissa')"
expect_out_match '^abscissa +iteration$'
expect_exit 0 fake "$KS" "$V" -e 'corner 3' -e 'plot roll to terminal size 200x50'
grep -q '^set key outside right' "$T/script" || fail "a 200-column chart's key is not beside it: $(grep 'set key' "$T/script")"
# to window without a display: in the terminal instead, saying why
expect_exit 0 fake "$KS" "$V" -e 'corner 3' -e 'plot roll to window'
expect_out_match '^written to +terminal$'
expect_out_match "^instead +no window: neither DISPLAY nor WAYLAND_DISPLAY"
finish
