#!/bin/sh
# tests/cli/guide_layout.sh - the contributor's guide (man/guide/contributing.md),
# the tree and tests/cli/layers.sh agree:
# - the guide's file list ("- `src/LAYER/FILE`: what it holds", one line a
#   file) names every .c and .h under src/ once, and no file that is not
#   there (each one missing or stale is named, with the line to add or remove);
# - the guide's layers ("- layer `src/X` includes: `src/A` `src/B`") are
#   the Makefile's LAYER_DIRS and the folders of src/;
# - layers.sh enforces exactly the guide's rule: in a scratch copy of the
#   tree, an include the guide allows (one of each allowed pair, all at once)
#   leaves layers.sh passing, and each include it forbids, planted alone,
#   makes layers.sh fail naming the planted file.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
need nm tsort objdump
scratch guide_layout
G=man/guide/contributing.md
[ -f "$G" ] || { fail "no $G"; finish; exit; }

# ---- the file list -----------------------------------------------------------
sed -n 's/^- `\(src\/[^`]*\)`: [^ ].*/\1/p' "$G" > "$T/listed"
sort "$T/listed" | uniq -d > "$T/twice"
[ -s "$T/twice" ] && fail "$G lists a file twice: $(tr '\n' ' ' < "$T/twice")"
sort -u "$T/listed" > "$T/listed.sorted"
find src -name '*.[ch]' | sort > "$T/tree"
[ -s "$T/tree" ] || fail "no sources under src/"
comm -23 "$T/tree" "$T/listed.sorted" | while read -r f; do
  echo "     FAIL: $G does not list $f: add the line '- \`$f\`: what it holds'"
done > "$T/missing"
comm -13 "$T/tree" "$T/listed.sorted" | while read -r f; do
  echo "     FAIL: $G lists $f, which is not in the tree: remove or rename its line"
done > "$T/stale"
cat "$T/missing" "$T/stale"
fails=$((fails + $(cat "$T/missing" "$T/stale" | wc -l)))

# ---- the layers ----------------------------------------------------------------
# "src/core src/core", "src/cmd src/core src/cmd", ...: a layer, then the
# layers whose headers its files may include
sed -n 's/^- layer `\(src\/[a-z]*\)` includes: \(.*\)$/\1 \2/p' "$G" | tr -d '`' > "$T/rules"
[ "$(wc -l < "$T/rules")" -ge 2 ] || { fail "$G states no rule of the layers ('- layer \`src/X\` includes: ...')"; finish; exit; }
guide_layers=$(awk '{ print $1 }' "$T/rules" | tr '\n' ' ' | sed 's/ $//')
make_layers=$(sed -n 's/^LAYER_DIRS *= *//p' Makefile | tr -s ' ' | sed 's/ $//')
[ "$guide_layers" = "$make_layers" ] || fail "the guide's layers ($guide_layers) are not the Makefile's LAYER_DIRS ($make_layers)"
tree_layers=$(for d in src/*/; do printf '%s\n' "${d%/}"; done | sort | tr '\n' ' ' | sed 's/ $//')
[ "$(printf '%s\n' $guide_layers | sort | tr '\n' ' ' | sed 's/ $//')" = "$tree_layers" ] ||
  fail "the guide's layers ($guide_layers) are not the folders of src/ ($tree_layers)"
[ -f build/libkinestat.a ] && [ -f build/libkscmd.a ] || { fail "build first (make): layers.sh reads build/libkinestat.a and build/libkscmd.a"; finish; exit; }

# a scratch copy of what layers.sh reads: the sources, the test and its
# library, the two archives
copy() {
  rm -rf "$T/w"; mkdir -p "$T/w/tests/cli" "$T/w/build"
  cp -R src "$T/w/src"; cp tests/lib.sh "$T/w/tests/"; cp tests/cli/layers.sh "$T/w/tests/cli/"
  ln -s "$PWD/build/libkinestat.a" "$PWD/build/libkscmd.a" "$T/w/build/"
}
# plant FROM TO: a file of layer FROM includes a header of layer TO; the
# file's name on stdout
plant() {
  h=$(ls "$2"/*.h 2>/dev/null | head -n 1); c=$(ls "$1"/*.c 2>/dev/null | head -n 1)
  [ -n "$h" ] && [ -n "$c" ] || { echo "no header in $2 or no source in $1" >&2; return 1; }
  printf '#include "%s"\n' "$(basename "$h")" >> "$T/w/$c"
  echo "$c"
}
layers() { (cd "$T/w" && KS=build/kinestat sh tests/cli/layers.sh) > "$T/layers.out" 2>&1; }
allowed() { awk -v f="$1" -v t="$2" '$1 == f { for (i = 2; i <= NF; i++) if ($i == t) ok = 1 } END { exit !ok }' "$T/rules"; }

# every include the guide allows, at once: layers.sh passes
copy; n=0
for from in $guide_layers; do for to in $guide_layers; do
  allowed "$from" "$to" || continue
  plant "$from" "$to" > /dev/null || fail "cannot plant $from -> $to"; n=$((n + 1))
done; done
layers || fail "layers.sh fails on the includes the guide allows ($n planted): $(grep FAIL "$T/layers.out" | head -3)"
# each include the guide forbids, alone: layers.sh fails and names it
forbidden=0
for from in $guide_layers; do for to in $guide_layers; do
  allowed "$from" "$to" && continue
  forbidden=$((forbidden + 1))
  copy; c=$(plant "$from" "$to") || { fail "cannot plant $from -> $to"; continue; }
  if layers; then fail "the guide forbids $from to include $to, and layers.sh passes with $c including one"
  elif ! grep -q "$c includes" "$T/layers.out"; then
    fail "layers.sh fails on $c including a header of $to, but does not name it: $(grep FAIL "$T/layers.out" | head -3)"
  fi
done; done
[ "$forbidden" -ge 1 ] || fail "the guide forbids no include between the layers"
finish
