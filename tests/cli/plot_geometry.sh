# plot geometry when the roll axis cannot be had (the springs left on
# cannot hold the body): the linkage is still drawn, the record says
# "roll_axis": null with a note why, and the command succeeds cleanly; with
# the springs on, the roll axis is there and no note.  A stand-in gnuplot:
# this needs no gnuplot.
. tests/lib.sh
T=$(mktemp -d /tmp/ks_plotgeo.XXXXXX)
trap 'rm -rf "$T"' EXIT
mkdir "$T/bin"
cat > "$T/bin/gnuplot" <<EOF
#!/bin/sh
cat > "$T/script"
echo "kinestat-terminal: dumb" >&2
echo "a text chart"
exit 0
EOF
chmod +x "$T/bin/gnuplot"
fake() { PATH="$T/bin:$PATH" "$@"; }

fake "$KSABS" -v "$VABS" --json -e 'plot geometry to terminal' -e 'spring FL off' -e 'spring FR off' \
  -e 'plot geometry to terminal' -e 'plot geometry front to terminal' -e 'plot geometry FL to terminal' \
  -e 'show vehicle' > "$T/out" 2> "$T/err"
rc=$?
[ $rc = 0 ] || fail "exit status $rc: $(cat "$T/err")"
[ -s "$T/err" ] && fail "messages on stderr: $(cat "$T/err")"
T=$T ks_lua <<'LUA' || fail "plot geometry records"
local json = dofile("tests/json.lua")
local r = {}
for l in io.lines(os.getenv("T") .. "/out") do r[#r + 1] = json.decode(l) end
assert(#r == 7, "7 records, got " .. #r)
local good, whole, front, fl = r[1], r[4], r[5], r[6]
assert(type(good.roll_axis) == "table" and math.abs(good.roll_axis.direction[1]) > 0.99, "springs on: the roll axis")
assert(good.note == nil, "springs on: no note")
assert(good.title:find("and the roll axis S_r", 1, true), "springs on: the title names S_r")
for name, g in pairs({ whole = whole, front = front }) do
  assert(g.roll_axis == json.null, name .. ": roll_axis is not null: " .. tostring(g.roll_axis))
  assert(type(g.note) == "string" and g.note:find("singular", 1, true), name .. ": no note why: " .. tostring(g.note))
  assert(not g.title:find("roll axis", 1, true), name .. ": the title promises S_r: " .. g.title)
  local n = {}
  for _, row in ipairs(g.rows) do n[row.element] = (n[row.element] or 0) + 1 end
  assert(n.links and n.links > 0 and not n["roll axis S_r"], name .. ": the linkage without S_r")
  assert(g.output == "terminal", name .. ": drawn")
end
assert(fl.roll_axis == nil and fl.note == nil, "one corner: no roll axis asked for")
LUA
grep -q 'roll axis S_r' "$T/script" && fail "the last chart (FL) draws a roll axis"
finish
