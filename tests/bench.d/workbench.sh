# tests/bench.d/workbench.sh - the workbench's speed (sourced by tests/bench.sh),
# in a real pseudo-terminal (a private tmux server, 120x40):
#   start-up to the prompt: from the exec of the process to the first prompt
#     drawn (and from main() on, as the workbench measures it), target 50 ms;
#   a command's dashboard update: reading the output and redrawing every
#     panel from the records after each of 100 commands, target 10 ms.
# The workbench writes its figures to KINESTAT_TIMING.  Prints figures;
# asserts nothing about time.
if command -v tmux >/dev/null 2>&1; then
  wb_tmp=$(mktemp -d /tmp/ks_bench_wb.XXXXXX)
  WB() { tmux -L "ks_bench_$$" -f /dev/null "$@"; }
  wb_get() { sed -n "s/^$1 //p" "$wb_tmp/t"; }
  # wb_session KEYS...: one dashboard session on the paper's vehicle
  wb_session() {
    rm -f "$wb_tmp/t" "$wb_tmp/t0"
    WB new-session -d -x 120 -y 40 "date +%s%N > $wb_tmp/t0; exec env KINESTAT_HISTORY= KINESTAT_TIMING=$wb_tmp/t TERM=screen build/kinestat vehicles/zhou2020.lua"
    WB send-keys "$@" 'quit!' Enter   # (quit! : the changes unsaved, quit would ask)
    i=0; while [ ! -s "$wb_tmp/t" ] && [ $i -lt 300 ]; do sleep 0.05; i=$((i + 1)); done
    WB kill-server 2>/dev/null
  }
  : > "$wb_tmp/startups"
  n=0
  while [ $n -lt 20 ]; do
    wb_session
    [ -s "$wb_tmp/t" ] || break
    # from the exec (the pane's date) to the prompt, and from main() on
    echo "$(cat "$wb_tmp/t0") $(wb_get prompt_epoch_ms) $(wb_get startup_to_prompt_ms)" >> "$wb_tmp/startups"
    n=$((n + 1))
  done
  [ $n -gt 0 ] && awk '{ v = $2 - $1 / 1e6; s += v; m += $3; if (NR == 1 || v < b) b = v }
    END { printf "%-48s %12.3f ms     (target 50 ms; best %.3f ms; from main() %.3f ms)\n",
          "workbench: start-up to the prompt", s / NR, b, m / NR }' "$wb_tmp/startups"
  set --
  i=0
  while [ $i -lt 25 ]; do
    set -- "$@" "set front.N3 1401.5 420 $((680 + i))" Enter 'corner 3.0' Enter 'select RL' Enter 'select front' Enter
    i=$((i + 1))
  done
  wb_session "$@"
  set --
  [ -s "$wb_tmp/t" ] && printf '%-48s %12s ms     (target 10 ms; max %s ms over %s commands)\n' \
    "workbench: dashboard update after a command" "$(wb_get dashboard_update_mean_ms)" \
    "$(wb_get dashboard_update_max_ms)" "$(wb_get dashboard_updates)"
  rm -rf "$wb_tmp" "${TMUX_TMPDIR:-/tmp}/tmux-$(id -u)/ks_bench_$$"
else
  echo "workbench: tmux is missing; no figures"
fi
