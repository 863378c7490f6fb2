# A word a user can type is spelled once: model, target, chart and option
# names appear as C string literals only in the grammar's tables
# (src/commands.c, src/vocab.c) and the model's own names (src/names.c) - issue 9.
. tests/lib.sh
words='paper linkage front rear FL FR RL RR both gradient geometry model= maxiter= objective= ay= apply= check=
  travel steer loads mc mode= axle= side= dist= tol= seed= rows= threads= quantities= points= lhs= step= top=
  tyre_radius='
# literals DIR: every such literal in DIR's C files outside the tables (comments aside)
literals() {
  for w in $words; do
    for f in "$1"/*.c "$1"/*.h; do
      [ -f "$f" ] || continue
      case $f in */names.c|*/commands.c|*/vocab.c|*/vocab_lua.c) continue;; esac
      # the code of each line, its comments taken out
      sed -e 's|/\*.*\*/||g' -e 's|^ *\*.*||' "$f" | grep -n "\"$w\"" | sed "s|^|$f:|"
    done
  done
}
hits=$(literals src)
[ -z "$hits" ] || fail "spelled outside the grammar tables: $hits"
# the search finds a literal planted in a copy of a command file
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
cp src/cmd_analysis.c "$d/"
printf 'static const char *m = "linkage";\n' >> "$d/cmd_analysis.c"
literals "$d" | grep -q 'cmd_analysis.c:.*"linkage"' || fail "the search misses a planted literal"
# the grammar's tables do hold them all
for w in paper linkage front rear both gradient geometry; do
  grep -q "\"$w\"" src/commands.c src/vocab.c src/names.c || fail "\"$w\" is in no table"
done
finish
