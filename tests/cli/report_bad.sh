# report refuses what it cannot write, before it computes anything, and
# leaves nothing behind: a name that is not .pdf or .html, a directory that
# is not there, a file kinestat did not write, the vehicle file; a Ctrl-C
# (the tests' hook, at its 4th section) writes nothing, keeps the old report
# as it was and leaves no scratch directory; without pdfunite a PDF is
# refused by name (the HTML page needs none).  A report written again
# replaces the old one by a rename (a new inode); the model stays unchanged.
. tests/lib.sh
need gnuplot
scratch report_bad
export KINESTAT_INIT=
mkdir "$T/tmp"
export TMPDIR="$T/tmp"
expect_refused "^kinestat: report: '$T/r\.txt': a report is written as PDF \(\.pdf\) or HTML \(\.html\); give a name that ends in \.pdf or \.html \(nothing was written\)" \
  -e "report $T/r.txt"
[ -e "$T/r.txt" ] && fail "r.txt was written"
expect_refused "^kinestat: report: cannot write '$T/no/r\.pdf': '$T/no' is not a directory \(nothing was written\)" -e "report $T/no/r.pdf"
echo 'my notes' > "$T/notes.html"
expect_refused "^kinestat: report: '$T/notes\.html' exists and kinestat did not write it \(it is not a PDF file or kinestat's HTML report\)" \
  -e "report $T/notes.html"
[ "$(cat "$T/notes.html")" = 'my notes' ] || fail "notes.html changed"
cp "$V" "$T/v.pdf"
expect_refused "^kinestat: report: '$T/v\.pdf' exists and kinestat did not write it" -e "report $T/v.pdf"
cmp -s "$V" "$T/v.pdf" || fail "v.pdf changed"
expect_refused "usage: report FILE\.pdf\|FILE\.html \[paper=a4\|letter\] \[ay=AY\]|paper" -e "report $T/r.pdf paper=a5"

# written, then written again: a new file renamed into place
expect_exit 0 "$KS" -v "$V" -e "report $T/r.html"
i1=$(stat -c %i "$T/r.html")
cp "$T/r.html" "$T/old.html"
expect_exit 0 "$KS" -v "$V" -e "report $T/r.html"
[ "$(stat -c %i "$T/r.html")" != "$i1" ] || fail "the report was written in place, not renamed over the old one"
head -c 15 "$T/r.html" | grep -q '<!DOCTYPE html>' || fail "the second report is not an HTML page"

# Ctrl-C at the 4th section: nothing written, the old report kept, the workbench goes on
printf 'report %s/r.html\nshow hardpoints\n' "$T" > "$T/in"
expect_exit 1 env KINESTAT_TEST_INTERRUPT_AT=4 "$KS" --plain "$V" < "$T/in"
unwrap /tmp/ks_out.$$ > "$T/out"
grep -q 'report: interrupted (Ctrl-C) at 4 of 24 sections: nothing was written; the model is unchanged' "$T/out" /tmp/ks_err.$$ \
  || fail "not interrupted at the 4th section: $(cat "$T/out" /tmp/ks_err.$$ | grep -i interr)"
cmp -s "$T/r.html" "$T/old.html" || fail "the interrupted report changed the old one"
grep -Eq '^    N7 +1185\.0000 +370\.0000 +332\.0000 +mm' "$T/out" || fail "the workbench did not go on, or N7 moved"
[ -z "$(ls "$T/tmp")" ] || fail "scratch files left: $(ls "$T/tmp")"

# no pdfunite: the PDF refused by name, the HTML page still written
mkdir "$T/bin"
for d in $(echo "$PATH" | tr : ' '); do [ -x "$d/gnuplot" ] && ln -sf "$d/gnuplot" "$T/bin/gnuplot" && break; done
expect_exit 1 env PATH="$T/bin" "$KSABS" -v "$V" -e "report $T/p.pdf"
expect_err_match "^kinestat: report: cannot run pdfunite \(it is not on PATH\), which joins a PDF report's pages: install Debian's poppler-utils, or write FILE\.html \(nothing was written\)"
[ -e "$T/p.pdf" ] && fail "p.pdf was written without pdfunite"
expect_exit 0 env PATH="$T/bin" "$KSABS" -v "$V" -e "report $T/p.html"
[ -z "$(ls "$T/tmp")" ] || fail "scratch files left: $(ls "$T/tmp")"
finish
