# the man page renders without a warning from groff (-ww: all warnings), and
# its markup holds together where groff does not warn: every .nf has its .fi
# before the next paragraph or section, every .RS its .RE within its
# section, an example block holds commands only (a block left open runs on
# into the prose after it), every file of FILES is a tagged paragraph of its
# own as man renders it, and each form's line under a command is named by
# its form ("mc N: ...", not a detached "N samples.")
. tests/lib.sh
need groff man
scratch man_render
M=build/man/kinestat.1
make --no-print-directory -s $M >/dev/null 2>&1 || fail "make $M"
groff -man -ww -z $M 2> build/tests/out/man_render.warn
[ -s build/tests/out/man_render.warn ] && fail "groff warns: $(head -5 build/tests/out/man_render.warn)"

# markup(FILE): the faults of FILE's .nf/.fi, .RS/.RE and example blocks, one a line
markup() {
  awk '
    /^\.SH / { if (nf) print "the .nf of line " nf " has no .fi before the section at line " NR
               if (rs > 0) print rs " .RS without .RE before the section at line " NR
               nf = 0; rs = 0; sec = $0; next }
    /^\.(SS|TP|PP|TQ|IP)( |$)/ { if (nf) { print "the .nf of line " nf " has no .fi before the " $1 " at line " NR; nf = 0 } }
    /^\.nf$/ { if (nf) print "the .nf of line " nf " has no .fi before the .nf at line " NR; nf = NR; next }
    /^\.fi$/ { if (!nf) print "a .fi without .nf at line " NR; nf = 0; next }
    /^\.RS( |$)/ { rs++ }
    /^\.RE( |$)/ { if (--rs < 0) { print "a .RE without .RS at line " NR; rs = 0 } }
    nf && sec == ".SH EXAMPLES" && !/^(kinestat |(echo|printf) .*\| kinestat )/ {
      print "line " NR " of an example block is no command (a block left open?): " substr($0, 1, 60) }
    END { if (nf) print "the .nf of line " nf " has no .fi"; if (rs > 0) print rs " .RS without .RE at the end" }
  ' "$1"
}
markup $M > "$T/markup" 2>&1 || true
[ -s "$T/markup" ] && fail "the man page's markup: $(head -5 "$T/markup")"
# the check finds the faults it is for: a block without .fi/.RE, a lone .RS
sed '0,/^\.fi$/{/^\.fi$/d}' $M > "$T/nofi"
markup "$T/nofi" | grep -q 'has no .fi' || fail "markup() does not find a missing .fi"
sed '0,/^\.RE$/{/^\.RE$/d}' $M > "$T/nore"
markup "$T/nore" | grep -q '.RS without .RE' || fail "markup() does not find a missing .RE"

# FILES: each path there (the tree's, or ~/...) is the tag of its own paragraph
MANWIDTH=80 man -l $M 2>/dev/null | sed -n '/^FILES$/,/^[A-Z]/p' > "$T/files"
n=0
for p in $(sed -n '/^\.SH FILES$/,/^\.SH /p' $M | awk 'tp && /^\.I [^ ]*$/ { print $2 } { tp = /^\.TP$/ }' | sed 's/\\-/-/g'); do
  case $p in '~/'*) ;; *) [ -e "$p" ] || continue ;; esac
  n=$((n + 1))
  grep -Fxq "       $p" "$T/files" || fail "FILES: $p is not the tag of its own paragraph in man's rendering"
done
[ $n -ge 7 ] || fail "FILES: only $n paths found"
# and the check finds a lost .TP
awk '/^\.TP$/ { held = 1; next } held { if ($0 != ".I scripts/kinestat\\-parallel") print ".TP"; held = 0 } { print }' $M > "$T/notp"
grep -q '^\.I scripts/kinestat\\-parallel$' "$T/notp" || fail "the planted fault has no scripts/kinestat-parallel entry"
MANWIDTH=80 man -l "$T/notp" 2>/dev/null | grep -Fxq '       scripts/kinestat-parallel' &&
  fail "the FILES check does not see a lost .TP"

# COMMANDS: a form's line (after .br) starts with its form in bold, the command's name first
sed -n '/^\.SH COMMANDS$/,/^\.SH /p' $M | awk '
  /^\.TP$/ { getline; split($0, w, " "); cmd = w[2]; next }
  /^\.br$/ { getline; if (index($0, "\\fB" cmd) != 1) print cmd ": " substr($0, 1, 60) }' > "$T/forms"
[ -s "$T/forms" ] && fail "a form's line not named by its form: $(head -3 "$T/forms")"
MANWIDTH=200 man -l $M 2>/dev/null > "$T/render"
grep -Eq '^ +mc N: solve N samples and give their statistics\.$' "$T/render" || fail "mc's form N is not named"
grep -Eq '^ +mc summary FILE: the statistics and contributions of a rows file of mc' "$T/render" || fail "mc summary's form"
grep -Eq '^ +steer RACK_MM: move the rack by RACK_MM mm' "$T/render" || fail "steer's form RACK_MM is not named"
grep -Eq '^ +steer curve FROM TO STEP: steer angles' "$T/render" || fail "steer curve's form is not named"
finish
