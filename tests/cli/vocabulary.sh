# A word a user can type is spelled once (so help, completion, the man page
# and the parser cannot disagree): the names of the commands and of the
# charts, the option keys and the model's and the
# targets' words appear as C string literals only in the grammar's tables
# (src/cmd/commands.c, src/cmd/vocab.c, the vocabulary's bytecode) and the model's own names
# (src/core/names.c); the code takes them from there (a->cmd->name, gram_lead,
# gram_opt_key, ks_commands[KC_...], ks_chart_names).  The command and
# chart names and the option keys are read from the man page's list that
# the table writes (kinestat --help-roff), so that a new command, chart or
# option is searched for at once.
#
# Three searches in every C file of src/ (comments aside):
#  - a literal that is such a word: "sweep", "roll", "model=";
#  - a literal that starts with a command's name followed by ':', or by a
#    space and what follows a command's name on a command line or in its
#    message: a '%' (a word filled in), an upper-case word (AY, FILE), a
#    digit, or a word of the synopses ("sweep: ...", "set %s: ...",
#    "show vehicle", "mc summary: ...");
#  - a literal that tells what to type: run, help or as before a command's
#    name ("(run corner AY first)", "(help mc lists them)", "(as analyze
#    AY)"), which the table's gram_say and gram_command_name give.
# Not the command vocabulary, and left alone:
#  - the keys and labels of records (and of Lua tables): "springs" a
#    record's member, "roll" the label of a column are the results' words,
#    not what one types.  A key is a literal that is the second argument
#    of a record or field function (rec_str(r, "cg", ...), child(r, "undo"),
#    lua_getfield(L, i, "spring")), a label one that ends a rec_label or
#    chart_num statement;
#  - the glossary's terms (src/cmd/cmd_teach.c: help terms explains "baseline"
#    and "load model" as the engineering words they are);
#  - the value sets of other words that happen to be spelled as a chart:
#    the quantities (src/core/quantities.c: roll is a quantity) and the travel
#    modes (src/core/travel.c: roll is a mode), tables the grammar points to;
#  - the vehicle file's own words (src/cmd/lua_vehicle.c, src/cmd/save_patch.c:
#    its fields cg and spring; src/cmd/lua_sandbox.c: the names of Lua's base
#    library, select among them);
#  - gnuplot's language: src/cmd/plot.c writes gnuplot scripts, whose `set` is
#    gnuplot's command (set title, set terminal);
#  - the dashboard's panels (src/front/tui.c, the rows it puts): "load FL" is a
#    wheel's load, "roll" the quantity of a panel row; its command lines
#    and its hints take the commands' names from the table
#    (ks_commands[KC_SHOW].name) like every other file, so the second
#    search holds in the rest of it.
. tests/lib.sh
roff=$("$KS" --help-roff) || { fail "kinestat --help-roff failed"; finish; exit; }
# every command's name (the word after each .TP), every chart (plot's forms),
# every KEY= option (the man page's "\fBCMD KEY=\fR: ..." lines)
commands=$(printf '%s\n' "$roff" | awk '/^\.TP/ { getline; print $2 }' | sort -u)
charts=$(printf '%s\n' "$roff" | awk '$1 == ".B" && $2 == "plot" { print $3 }' | sort -u)
keys=$(printf '%s\n' "$roff" | sed -n 's/^\\fB[a-z!]* \([a-z_]*=\)\\fR.*/\1/p' | sort -u)
# what may follow a command's name: the lower-case words of the synopses
follow=$(printf '%s\n' "$roff" | awk '$1 == ".B" { $1 = ""; print }' | tr '[]|=., ' '\n' |
  grep -E '^[a-z][a-z_0-9!]*$' | sort -u)
for w in sweep plot corner set show mc doe export load quit!; do
  printf '%s\n' "$commands" | grep -qx -- "$w" || fail "the man page's list has no command $w"
done
for w in roll springs cg gradient geometry sweep loads travel steer mc; do
  printf '%s\n' "$charts" | grep -qx -- "$w" || fail "the man page's list has no chart $w"
done
for w in model= tol= rows= dx= tyre_radius=; do
  printf '%s\n' "$keys" | grep -qx -- "$w" || fail "the man page's list has no option $w"
done
words="paper linkage front rear FL FR RL RR both apply check $commands $charts $keys"
alt() { printf '%s\n' "$@" | tr ' ' '\n' | grep -v '^$' | sort -u | paste -sd'|'; }
exact="\"($(alt $words))\""
lead="\"($(alt $commands))(:| [%A-Z0-9-]| ($(alt $follow))\\b)"
hint="\"[^\"]*\\b(run|help|as) ($(alt $commands))( [^=]|\\)|\")"
# the code of FILE: its comments out, the keys and labels of records (and
# the glossary's terms) blanked
code() {
  sed -e 's|/\*.*\*/||g' -e 's|^[ \t]*/\?\*.*||' \
      -e 's/\(\(rec_[a-z_]*\|chart_num\|num_or_null\|child\|num\|str\|boolean\|member\|num_at\|read_vec\|want\)([^",]*, \)"[^"]*"/\1KEY/g' \
      -e 's/\(lua_[gs]etfield([^",]*, [^",]*, \)"[^"]*"/\1KEY/g' \
      -e '/\(rec_label\|chart_num\)(/s/, "[^"]*");$/, LABEL);/' "$1" |
    case $1 in */cmd_teach.c) sed 's/^\([[:space:]]*{ \)"[^"]*", "/\1TERM, "/';; *) cat;; esac
}
# literals DIR: every such literal in DIR's C files outside the tables
literals() {
  for f in "$1"/*.c "$1"/*.h "$1"/*/*.c "$1"/*/*.h; do
    [ -f "$f" ] || continue
    case $f in */names.c|*/commands.c|*/vocab.c|*/vocab_lua.c) continue;; esac
    case $f in */quantities.c|*/travel.c|*/lua_vehicle.c|*/lua_sandbox.c|*/save_patch.c|*/tui.c) words=;; *) words=1;; esac
    { [ -n "$words" ] && code "$f" | grep -nE -- "$exact"
      code "$f" | grep -nE -- "$lead|$hint" | case $f in */plot.c) grep -v '"set ';; */tui.c) grep -v 'put(';; *) cat;; esac
    } | sort -un | sed "s|^|$f:|"
  done
}
hits=$(literals src)
[ -z "$hits" ] || fail "spelled outside the grammar tables:
$hits"
# the searches find literals planted in a copy of a command file: a word, a
# message led by a command ("sweep: ..."), a command line ("set %s ...")
d=$(mktemp -d); trap 'rm -rf "$d"' EXIT
for plant in '"linkage"' '"mc"' '"springs"' '"tol="' '"sweep: cannot start a thread"' '"set %s: X Y Z is missing"' \
    '"show result: no result"' '"help mc lists them"' '"run corner AY first"' '"load FILE first"' \
    '"%s: no result yet (run corner AY first)"' '"linear (as analyze AY)"' '"quantity (help mc lists them)"'; do
  cp src/cmd/cmd_analysis.c "$d/"
  printf 'static const char *m = %s;\n' "$plant" >> "$d/cmd_analysis.c"
  literals "$d" | grep -qF "cmd_analysis.c:" || fail "the search misses a planted $plant"
done
# (English is no command line: "load transfer", "spring rate")
cp src/cmd/cmd_analysis.c "$d/"
printf 'static const char *m[] = { "load transfer front", "spring rate" };\n' >> "$d/cmd_analysis.c"
[ -z "$(literals "$d")" ] || fail "English taken for a command line: $(literals "$d")"
# and one in a file with its own words, and a record's key and label, which are not
cp src/front/tui.c "$d/"
printf 'static const char *m = "sweep: no sweep";\n' >> "$d/tui.c"
literals "$d" | grep -q 'tui.c:' || fail "the search misses a command's message in the dashboard"
rm -f "$d"/*.c
printf 'static void f(struct rec *r)\n{\n\trec_label(rec_str(r, "sweep", "x"), "roll");\n}\n' > "$d/keys.c"
[ -z "$(literals "$d")" ] || fail "a record's key or label taken for the vocabulary: $(literals "$d")"
# the grammar's tables do hold them all
for w in paper linkage front rear both gradient geometry; do
  grep -q "\"$w\"" src/cmd/commands.c src/cmd/vocab.c src/core/names.c || fail "\"$w\" is in no table"
done
finish
