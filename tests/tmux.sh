# tests/tmux.sh - the dashboard through a real pseudo-terminal, for the
# tests under tests/pty (sourced; run from the top of the tree): a private
# tmux server for each session (-L), a temporary HOME and history file, so
# that the user's tmux, ~/.kinestat_history and ~/.inputrc are never
# touched; every wait polls the screen in a bounded loop (nothing depends
# on timing).
# (after tests/lib.sh: its fail, poll and wait_for)
tmp=$(mktemp -d /tmp/ks_pty.XXXXXX)
SOCK="ks_pty_$$"; socks=""
T() { tmux -L "$SOCK" -f /dev/null "$@"; }
cleanup() {
  for s in $socks; do
    tmux -L "$s" kill-server 2>/dev/null
    rm -f "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/$s"   # the socket file stays behind
  done
  rm -rf "$tmp"
}
trap cleanup EXIT
: > "$tmp/inputrc"   # readline with no configuration of the user's
args=""              # the options start passes to kinestat
wrap=""              # a program start runs kinestat under (tests/pty/quiet_resize)
screen() { T capture-pane -p -N -t ks; }
# the line of the cursor (the command line) matches REGEX
wait_cmdline() {
  poll cmdline_is "$1" && return 0
  fail "the command line never showed /$1/ (it shows: $(cat "$tmp/line"))"; return 1
}
cmdline_is() {
  y=$(T display -p -t ks '#{cursor_y}' 2>/dev/null)
  screen 2>/dev/null | sed -n "$((${y:-0} + 1))p" > "$tmp/line"
  grep -Eq -- "$1" "$tmp/line"
}
# wait_in FILTER REGEX [WHAT]: poll until what FILTER (a command word and its
# arguments, reading the screen) prints matches REGEX
wait_in() {
  poll filtered_is "$1" "$2" && return 0
  fail "${3:-the screen} never showed /$2/; it was:"; sed 's/^/     | /' "$tmp/view"; return 1
}
filtered_is() { screen 2>/dev/null | $1 > "$tmp/view"; grep -Eq -- "$2" "$tmp/view"; }
# filters: the screen with wrapped rows (indented by two) joined to the row
# before and runs of spaces squeezed; the output panel's first row; the N
# rows above the status bar
joined() { awk 'NR > 1 && /^  [^ ]/ { sub(/^ +/, ""); prev = prev " " $0; next } NR > 1 { print prev } { prev = $0 } END { print prev }' | tr -s ' '; }
top() { awk '/^-- output/ { getline; print; exit }'; }
above() { awk -v n="$1" '/\| [0-9]+x[0-9]+ \|/ { for (k = NR - n; k < NR; k++) print row[k]; exit } { row[NR] = $0 }'; }
# TEXT as an extended regular expression that matches just TEXT
literal() { printf '%s\n' "$1" | sed 's/[][\.*^$(){}+?|]/\\&/g'; }
wait_file() { poll test -s "$1"; }
# to_page TEXT: F2 from the first page of panels through those the layout
# reports (KINESTAT_LAYOUT=$tmp/layout) until the screen holds TEXT (a basic
# regular expression); $page is the page shown then
to_page() {
  pages=$(awk '/^page / { print $3 }' "$tmp/layout")
  page=1
  while [ "$page" -lt "$pages" ] && ! screen | grep -q -- "$1"; do
    keys F2
    page=$((page + 1))
    wait_in "cat $tmp/layout" "^page $page $pages\$" "page $page after F2"
  done
}
keys() { T send-keys -t ks "$@"; }
# start NAME [ENV...]: the workbench on the paper's vehicle in a 120x40 pane;
# on exit the pane's shell writes the exit status and the terminal state
start() {
  name=$1; shift
  cat > "$tmp/$name.sh" <<EOF
cd "$PWD"
trap : INT   # the pane's shell outlives a Ctrl-C meant for the workbench
ulimit -c 0  # the SIGSEGV case leaves no core file
stty -g > "$tmp/$name.before"
env HOME="$tmp" KINESTAT_HISTORY="$tmp/history" INPUTRC="$tmp/inputrc" TERM=screen $* sh -c 'echo \$\$ > "$tmp/$name.pid"; exec $wrap $KS $args vehicles/zhou2020.lua'
echo \$? > "$tmp/$name.exit"
stty -g > "$tmp/$name.after"
sleep 300
EOF
  SOCK="ks_pty_$$_$name"; socks="$socks $SOCK"   # a tmux server of its own
  T new-session -d -s ks -x 120 -y 40 "sh $tmp/$name.sh"
}
# the session ended with STATUS and the terminal exactly as before
ended() {
  wait_file "$tmp/$1.exit" || { fail "$1: the workbench did not exit; the screen:"; screen | sed 's/^/     | /'; return; }
  [ "$(cat "$tmp/$1.exit")" = "$2" ] || fail "$1: exit status $(cat "$tmp/$1.exit"), want $2"
  wait_file "$tmp/$1.after"
  cmp -s "$tmp/$1.before" "$tmp/$1.after" || fail "$1: the terminal was not restored (stty -g differs)"
  [ "$(T display -p -t ks '#{alternate_on}')" = 0 ] || fail "$1: still on the alternate screen"
}
