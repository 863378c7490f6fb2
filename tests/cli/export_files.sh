# export WHAT FILE.csv: a new file (mkstemp) renamed into place, as save:
# a symbolic link's target is written (the link stays), the old mode is
# kept, a new file gets 0666 & ~umask; a FIFO or a character device is
# written as it is (a FIFO without a reader fails at once); a file
# descriptor of the process (/dev/stdout, /dev/fd/N) is written at its
# offset; anything else that is not a regular file is refused by name.
# Everything happens in a temporary directory: nothing under /dev is replaced.
. tests/lib.sh
T=$(mktemp -d /tmp/ks_export.XXXXXX)
trap 'rm -rf "$T"' EXIT
ks() { "$KSABS" -v "$VABS" -e 'corner 3' "$@"; }
csv_ok() { # csv_ok FILE WHAT: the roll CSV, whole
  [ "$(head -n 1 "$1")" = iteration,roll_deg,pitch_deg ] && [ "$(grep -c '^[0-9],' "$1")" = 7 ] ||
    fail "$2: not the roll CSV: $(head -c 200 "$1")"
}
in_order() { # in_order FILE WHAT: corner's output, the whole CSV, then show vehicle's
  a=$(grep -n '^roll  ' "$1" | cut -d: -f1); h=$(grep -nx 'iteration,roll_deg,pitch_deg' "$1" | cut -d: -f1)
  m=$(grep -n '^mass  ' "$1" | cut -d: -f1)
  [ -n "$a" ] && [ -n "$h" ] && [ -n "$m" ] && [ "$a" -lt "$h" ] && [ "$h" -lt "$m" ] &&
    [ "$(grep -c '^[0-9],[-0-9.e]*,[-0-9.e]*$' "$1")" = 7 ] || fail "$2: not the output, the CSV, the output: $(cat "$1")"
}

# a symbolic link: its target is written, keeping its mode; the link stays
# (the target a CSV kinestat wrote: its header)
printf 'iteration,roll_deg,pitch_deg\n0,0,0\n' > "$T/real.csv"
chmod 604 "$T/real.csv"
ln -s real.csv "$T/link.csv"
expect_exit 0 ks -e "export roll $T/link.csv"
[ -L "$T/link.csv" ] && [ "$(readlink "$T/link.csv")" = real.csv ] || fail "export replaced the symbolic link"
csv_ok "$T/real.csv" "the link's target"
[ "$(mode "$T/real.csv")" = 604 ] || fail "the exported file has mode $(mode "$T/real.csv"), want the old 604"
(umask 027; ks -e "export roll $T/new.csv" > /dev/null 2>&1) || fail "export of a new file failed"
[ "$(mode "$T/new.csv")" = 640 ] || fail "a new CSV under umask 027 has mode $(mode "$T/new.csv"), want 640"

# a FIFO is written in place; without a reader it fails at once instead of hanging.
# kinestat opens it without waiting (O_NONBLOCK), which needs a reader there
# already: the test's own open for writing waits until cat has opened it,
# and holds it open until kinestat is done (cat's end of file comes after)
mkfifo "$T/fifo"
cat "$T/fifo" > "$T/from_fifo" &
reader=$!
exec 3> "$T/fifo"
expect_exit 0 timeout 20 "$KSABS" -v "$VABS" -e 'corner 3' -e "export roll $T/fifo"
exec 3>&-
wait $reader
[ -p "$T/fifo" ] || fail "export replaced the FIFO"
csv_ok "$T/from_fifo" "through the FIFO"
expect_exit 1 timeout 20 "$KSABS" -v "$VABS" -e 'corner 3' -e "export roll $T/fifo"
expect_err_match "export: cannot write '$T/fifo': no process is reading the FIFO"
[ -p "$T/fifo" ] || fail "export replaced the FIFO (no reader)"

# a directory, a dangling link: refused by name, left alone
mkdir "$T/dir"
ln -s nowhere "$T/dangling"
expect_exit 1 ks -e "export roll $T/dir"
expect_err_match "export: cannot write '$T/dir': it is a directory, not a regular file"
expect_exit 1 ks -e "export roll $T/dangling"
expect_err_match "export: cannot write '$T/dangling': it is a symbolic link to a file that does not exist"
[ -d "$T/dir" ] && [ -L "$T/dangling" ] && [ ! -e "$T/nowhere" ] || fail "export changed the directory or the link"

# the process's own output: /dev/stdout through a pipe, /dev/fd/3 and
# /proc/self/fd/3 open on a file (written where the output has got to)
ks --plain -e "export roll /dev/stdout" -e 'show vehicle' | cat > "$T/piped"
in_order "$T/piped" "/dev/stdout through a pipe"
for name in /dev/fd/3 /proc/self/fd/3; do
  ks --plain -e "export roll $name" -e 'show vehicle' > "$T/fd3" 3>&1 ||
    fail "$name open on a file: exit status $?"
  in_order "$T/fd3" "$name open on a file"
done
[ -z "$(ls -A "$T" | grep -E '\.(tmp[0-9]+|[A-Za-z0-9]{6})$')" ] || fail "temporary files left: $(ls -A "$T")"
finish
