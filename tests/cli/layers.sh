# The layers are folders and call only downward, in the sources and at link
# level: a file of src/core includes no header of src/cmd or src/front, one
# of src/cmd none of src/front, and every source is in one of the three; the
# core (build/libkinestat.a) needs nothing of the command layer, the front
# ends, Lua, curses or readline; the command layer (build/libkscmd.a)
# nothing of the front ends, curses or readline; and no object of either
# depends on itself through others (no link-level cycle).
. tests/lib.sh
need nm tsort objdump
# includes TOP: a line for each #include "..." of TOP/core or TOP/cmd that
# reaches up a layer, or to a header of no layer
includes() {
  for f in "$1"/core/*.[ch] "$1"/cmd/*.[ch]; do
    [ -f "$f" ] || continue
    layer=$(basename "$(dirname "$f")")
    sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f" | while read -r h; do
      if [ -f "$1/front/$h" ]; then echo "$f includes the front ends' $h"
      elif [ "$layer" = core ] && [ -f "$1/cmd/$h" ]; then echo "$f includes the command layer's $h"
      elif [ ! -f "$1/$layer/$h" ] && [ ! -f "$1/core/$h" ]; then echo "$f includes $h, a header of no layer below it"
      fi
    done
  done
}
bad=$(includes src); [ -z "$bad" ] || fail "a layer reaches up: $bad"
stray=$(ls src/*.[ch] 2>/dev/null); [ -z "$stray" ] || fail "sources outside the layers' folders: $stray"
# (and the check finds a core file that includes a command-layer header,
# and a command-layer file that includes a front end's)
d0=$(mktemp -d); mkdir "$d0/core" "$d0/cmd" "$d0/front"
: > "$d0/core/base.h"; : > "$d0/cmd/session.h"; : > "$d0/front/tui.h"
printf '#include "base.h"\n#include "session.h"\n' > "$d0/core/status.c"
printf '#include "tui.h"\n#include "base.h"\n#include "session.h"\n' > "$d0/cmd/x.c"
planted=$(includes "$d0"); rm -rf "$d0"
printf '%s\n' "$planted" | grep -q 'core/status\.c includes the command layer.s session\.h' ||
  fail "the include check misses a core file including session.h: $planted"
printf '%s\n' "$planted" | grep -q 'cmd/x\.c includes the front ends. tui\.h' ||
  fail "the include check misses a command-layer file including tui.h: $planted"
[ "$(printf '%s\n' "$planted" | grep -c .)" = 2 ] || fail "the include check reports more than the two planted: $planted"
core=build/libkinestat.a; layer=build/libkscmd.a
[ -f $core ] && [ -f $layer ] || { fail "build first (make)"; finish; exit; }
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
# OBJ DEF SYMBOL and OBJ UND SYMBOL lines of an archive
syms() { nm -A "$1" 2>/dev/null | awk '{ split($1, a, ":"); o = a[2]; sub(/:$/, "", o);
  if ($2 == "U") print o, "UND", $3; else if ($3 != "" && $2 ~ /[TDRBC]/) print o, "DEF", $3 }'; }
syms $core > "$d/core"; syms $layer > "$d/layer"
front='^(fe_|tui_|repl_|lapi_)'
curses='^(initscr|newterm|endwin|wmove|waddnstr|mvwaddnstr|wrefresh|getch|wgetch|keypad|cbreak|start_color)$'
readline='^(readline|rl_|add_history|read_history|write_history|history_)'
lua='^(lua_|luaL_|luaopen_)'
awk '$2 == "UND" { print $3 }' "$d/core" | sort -u > "$d/core.und"
awk '$2 == "DEF" { print $3 }' "$d/layer" | sort -u > "$d/layer.def"
bad=$(comm -12 "$d/core.und" "$d/layer.def"); [ -z "$bad" ] || fail "the core needs the command layer: $bad"
bad=$(grep -E "$front|$curses|$readline|$lua" "$d/core.und"); [ -z "$bad" ] || fail "the core needs a front end, curses, readline or Lua: $bad"
bad=$(awk '$2 == "UND" { print $3 }' "$d/layer" | sort -u | grep -E "$front|$curses|$readline")
[ -z "$bad" ] || fail "the command layer needs a front end, curses or readline: $bad"
# The three places where a layer reached past its own: the model's words
# (names.o, which every file below and above uses) need no other object of
# the core and define only their own ks_ names (the load models' too:
# cornering.c refers to them, not they to it); the command table's code (commands.o) calls nothing of a
# command's file, which it reaches through the table's entries only (its
# data, not its code: help terms is a form's run); the front ends ask the
# core's layout table nothing (the dashboard reads the points' aliases in
# the show hardpoints record)
awk '$1 == "names.o" && $2 == "DEF" { print $3 }' "$d/core" | grep -v '^ks_' > "$d/names.def"
[ -s "$d/names.def" ] && fail "names.o defines names of other files: $(cat "$d/names.def")"
awk '$1 != "names.o" && $2 == "DEF" { print $3 }' "$d/core" | sort -u > "$d/core.def.others"
awk '$1 == "names.o" && $2 == "UND" { print $3 }' "$d/core" | sort -u | comm -12 - "$d/core.def.others" > "$d/names.und"
[ -s "$d/names.und" ] && fail "names.o needs other objects of the core: $(cat "$d/names.und")"
awk '$1 ~ /^cmd_/ && $2 == "DEF" { print $3 }' "$d/layer" | sort -u > "$d/cmdfiles.def"
# (objdump -r of the archive: a "commands.o:" line before each member's
# relocations, a "RELOCATION RECORDS FOR [.text]:" line before each section's)
objdump -r $layer | awk '/^[^ ]*\.o: / { o = $1; sub(/:$/, "", o) }
  /^RELOCATION RECORDS FOR/ { sec = $4 } o == "commands.o" && sec ~ /^\[\.text/ && NF == 3 { v = $3; sub(/[-+]0x[0-9a-f]+$/, "", v); print v }' |
  sort -u > "$d/commands.text"
[ -s "$d/commands.text" ] || fail "no relocations found in commands.o's code (objdump output not understood)"
bad=$(comm -12 "$d/commands.text" "$d/cmdfiles.def"); [ -z "$bad" ] || fail "the command table's code calls a command's file: $bad"
for o in build/src/front/*.o; do
  bad=$(nm -u "$o" | awk '{ print $NF }' | grep -E '^susp_(layout|nkinds|kind)' | tr '\n' ' ')
  [ -z "$bad" ] || fail "$(basename "$o") asks the core's layout table: $bad"
done
# object -> object edges within both archives; tsort finds any loop
cat "$d/core" "$d/layer" > "$d/all"
awk '$2 == "DEF" { def[$3] = $1 } $2 == "UND" { und[NR] = $1 " " $3 }
  END { for (i in und) { split(und[i], u, " "); if (u[2] in def && def[u[2]] != u[1]) print u[1], def[u[2]] } }' "$d/all" |
  sort -u > "$d/edges"
[ -s "$d/edges" ] || fail "no dependencies found between the objects (nm output not understood)"
tsort "$d/edges" > /dev/null 2> "$d/loops" || true
[ -s "$d/loops" ] && fail "a link-level cycle: $(cat "$d/loops" | head -5)"
# and the check finds a planted cycle
printf 'a.o b.o\nb.o a.o\n' | tsort > /dev/null 2> "$d/planted" || true
[ -s "$d/planted" ] || fail "tsort does not report a planted cycle"
finish
