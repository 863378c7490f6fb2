# sweep in a real terminal (tmux): a long sweep shows its progress, Ctrl-C
# stops it with the model unchanged, the finished rows kept (export sweep
# writes them), and the workbench goes on; in the line mode and in the
# dashboard.  Every wait polls in a bounded loop.
. tests/lib.sh
need tmux
tmp=$(mktemp -d /tmp/ks_sweep.XXXXXX)
SOCK="ks_sweep_$$"
T() { tmux -L "$SOCK" -f /dev/null "$@"; }
trap 'for m in plain dashboard; do SOCK="ks_sweep_$$_$m"; T kill-server 2>/dev/null; done; rm -rf "$tmp"' EXIT
wait_for() { # wait_for REGEX WHAT: poll the screen (at most ~20 s)
  i=0
  while [ $i -lt 200 ]; do
    T capture-pane -p -N -t ks > "$tmp/screen" 2>/dev/null
    grep -Eq -- "$1" "$tmp/screen" && return 0
    sleep 0.1; i=$((i + 1))
  done
  fail "$2 never showed /$1/; the screen was:"; sed 's/^/     | /' "$tmp/screen"; return 1
}
: > "$tmp/inputrc"
for mode in --plain dashboard; do
  opt=$mode; [ "$mode" = dashboard ] && opt=
  SOCK="ks_sweep_$$_${mode#--}"
  T new-session -d -s ks -x 120 -y 40 "env HOME=$tmp KINESTAT_HISTORY=$tmp/history INPUTRC=$tmp/inputrc TERM=screen $KS $opt $V; sleep 300"
  wait_for 'kinestat> *$' "$mode: the prompt" || continue
  # sweeps of 10001 cornering solves, one after the other until Ctrl-C: the
  # progress of one shows once it has run 0.3 s, and the Ctrl-C always
  # lands in a sweep, however fast the machine (nothing here is timed)
  T send-keys -t ks 'while true do kinestat.sweep("front.N3", "z", 600, 750, 0.015, "corner", {threads = 1}) end' Enter
  wait_for 'what-if at 6[0-9.]+ mm' "$mode: the sweep's progress"
  T send-keys -t ks C-c
  wait_for 'interrupted' "$mode: the interruption"
  T send-keys -t ks "export sweep $tmp/kept.csv" Enter
  wait_for 'rows +[0-9]+' "$mode: the finished rows kept"
  [ "$(sed -n 2p "$tmp/kept.csv" | cut -d, -f1)" = 600 ] || fail "$mode: the kept rows do not start at z = 600"
  T send-keys -t ks 'r = kinestat.sweep("FL.N3", "z", 672, 672, 1); print(string.format("K_FL at %g: %.3f", r.rows[1].z_mm, r.rows[1].K_FL_N_per_mm))' Enter
  wait_for 'K_FL at 672: 22\.18[67]' "$mode: the model unchanged (K FL 22.187 at N3 z 672)"
  T send-keys -t ks 'quit' Enter
  T kill-server 2>/dev/null
done
finish
