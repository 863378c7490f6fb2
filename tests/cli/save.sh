# save FILE: a new file renamed into place, which never replaces what is
# not a regular file (refused, naming it, the model's file name unchanged),
# writes the file a symbolic link points to (the link stays), keeps the old
# file's permission bits and gives a new file 0666 & ~umask.  Everything
# happens in a temporary directory: nothing under /dev is touched.
. tests/lib.sh
T=$(mktemp -d /tmp/ks_save.XXXXXX)
trap 'rm -rf "$T"' EXIT
leftovers() { ls -A "$T" | grep -E '\.[A-Za-z0-9]{6}$' | tr '\n' ' '; }

# a symbolic link: its target is written, keeping its mode; the link stays
# (a file save wrote: one written by hand keeps its comments, tests/cli/whatif.sh)
echo '-- kinestat vehicle file (written by kinestat save)' > "$T/real.lua"
chmod 640 "$T/real.lua"
ln -s real.lua "$T/link.lua"
expect_exit 0 "$KSABS" -v "$VABS" -e "save $T/link.lua"
[ -L "$T/link.lua" ] || fail "save replaced the symbolic link by a file"
[ "$(readlink "$T/link.lua")" = real.lua ] || fail "the link points elsewhere: $(readlink "$T/link.lua")"
head -n 1 "$T/real.lua" | grep -q '^-- kinestat vehicle file' || fail "the link's target was not written: $(head -n 1 "$T/real.lua")"
[ "$(mode "$T/real.lua")" = 640 ] || fail "the saved file has mode $(mode "$T/real.lua"), want the old 640"
expect_exit 0 "$KSABS" -v "$T/link.lua" -e 'show vehicle'
# a link into another directory: the file is replaced there, the temporary file made beside it
mkdir "$T/sub"
cp "$T/real.lua" "$T/sub/deep.lua"
chmod 604 "$T/sub/deep.lua"
ln -s sub/deep.lua "$T/deep.lua"
expect_exit 0 "$KSABS" -v "$VABS" -e "save $T/deep.lua"
[ -L "$T/deep.lua" ] && [ "$(mode "$T/sub/deep.lua")" = 604 ] || fail "link into sub/: link or mode lost"
cmp -s "$T/real.lua" "$T/sub/deep.lua" || fail "link into sub/: the target differs from a direct save"

# an existing file keeps its mode whatever the umask; a new one gets 0666 & ~umask
echo '-- kinestat vehicle file (written by kinestat save)' > "$T/open.lua"
chmod 644 "$T/open.lua"
(umask 077; "$KSABS" -v "$VABS" -e "save $T/open.lua" > /dev/null 2>&1) || fail "save over a file failed"
[ "$(mode "$T/open.lua")" = 644 ] || fail "a saved 644 file became $(mode "$T/open.lua")"
(umask 027; "$KSABS" -v "$VABS" -e "save $T/new.lua" > /dev/null 2>&1) || fail "save of a new file failed"
[ "$(mode "$T/new.lua")" = 640 ] || fail "a new file under umask 027 has mode $(mode "$T/new.lua"), want 640"
(umask 022; "$KSABS" -v "$VABS" -e "save $T/new2.lua" > /dev/null 2>&1) || fail "save of a new file failed"
[ "$(mode "$T/new2.lua")" = 644 ] || fail "a new file under umask 022 has mode $(mode "$T/new2.lua"), want 644"

# not a regular file: refused by name; the thing stays as it was
mkfifo "$T/fifo"
ln -s fifo "$T/tofifo"
mkdir "$T/dir"
ln -s nowhere "$T/dangling"
for f in fifo tofifo dir dangling; do
  expect_exit 1 "$KSABS" -v "$VABS" -e "save $T/$f"
  expect_err_match "save: cannot write '$T/$f'"
done
expect_exit 1 "$KSABS" -v "$VABS" -e "save $T/fifo"
expect_err_match "is a FIFO \(named pipe\), not a regular file \(nothing was written\)"
expect_exit 1 "$KSABS" -v "$VABS" -e "save $T/dir"
expect_err_match "is a directory, not a regular file"
[ -p "$T/fifo" ] || fail "save replaced the FIFO"
[ -L "$T/tofifo" ] && [ -p "$T/tofifo" ] || fail "save replaced the link to the FIFO"
[ -d "$T/dir" ] && [ -z "$(ls -A "$T/dir")" ] || fail "save changed the directory"
[ -L "$T/dangling" ] && [ ! -e "$T/nowhere" ] || fail "save followed or replaced the dangling link"
# the model keeps its file name after a refused save (and takes the new one after a good one)
printf 'save %s/fifo\nshow vehicle\nsave %s/ok.lua\nshow vehicle\n' "$T" "$T" |
  "$KSABS" --plain "$VABS" > "$T/out" 2> "$T/err"
grep -Eq "^file +$VABS\$" "$T/out" || fail "the model's file changed after a refused save: $(grep '^file' "$T/out")"
grep -Eq "^file +$T/ok.lua\$" "$T/out" || fail "the model's file is not the saved one: $(grep '^file' "$T/out")"
grep -q "save: cannot write '$T/fifo'" "$T/err" || fail "line mode: no message for the FIFO: $(cat "$T/err")"

# a directory that does not exist, one that cannot be written: named, nothing left behind
expect_exit 1 "$KSABS" -v "$VABS" -e "save $T/none/x.lua"
expect_err_match "save: cannot write '$T/none/x.lua': cannot create a file beside it: No such file or directory"
[ -z "$(leftovers)" ] || fail "temporary files left: $(leftovers)"
# a file that cannot be read (write-only) cannot be told apart from one of the
# user's: refused unless force (it was written over); as root, run as nobody,
# whom the permissions hold
mkdir "$T/wo"; printf 'my notes\n' > "$T/wo/notes.lua"; chmod 0200 "$T/wo/notes.lua"
as=""
if [ "$(id -u)" = 0 ]; then
  chmod o+x "$T"; chown -R nobody:nogroup "$T/wo"; as="setpriv --reuid=nobody --regid=nogroup --clear-groups"
fi
expect_exit 1 $as "$KSABS" -v "$VABS" -e "save $T/wo/notes.lua"
expect_err_match "save: $T/wo/notes\.lua cannot be read \(Permission denied\) to tell whether kinestat wrote it: save $T/wo/notes\\.lua force replaces it, or save to another file"
chmod 0600 "$T/wo/notes.lua"
[ "$(cat "$T/wo/notes.lua")" = "my notes" ] || fail "the unreadable file was replaced: $(head -c 100 "$T/wo/notes.lua")"
chmod 0200 "$T/wo/notes.lua"
expect_exit 0 $as "$KSABS" -v "$VABS" -e "save $T/wo/notes.lua force"
chmod 0600 "$T/wo/notes.lua"
expect_exit 0 "$KSABS" -v "$T/wo/notes.lua" -e 'show corners'
expect_out_match '^  K  wheel rate, eq. 25 \(N/mm\) +22\.1871 +22\.1871 +21\.2105'
finish
