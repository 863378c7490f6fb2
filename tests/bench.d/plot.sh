# plot.sh - whole processes of the sweeps and charts (sourced by tests/bench.sh: proc_ms)
printf '%-48s %12s ms     (target 100 ms + start)\n' "process: kinestat -e 'sweep ay 0 7 0.1'" \
  "$(proc_ms 10 build/kinestat -v vehicles/zhou2020.lua -e 'sweep ay 0 7 0.1')"
printf '%-48s %12s ms     (target 50 ms + start)\n' "process: kinestat -e 'sweep front.N3 z 600 750 1'" \
  "$(proc_ms 10 build/kinestat -v vehicles/zhou2020.lua -e 'sweep front.N3 z 600 750 1')"
if command -v gnuplot >/dev/null 2>&1; then
  mkdir -p build/tests/out
  printf '%-48s %12s ms     (target -)\n' "process: plot gradient 0 7 to PNG (gnuplot)" \
    "$(proc_ms 3 build/kinestat -v vehicles/zhou2020.lua -e 'plot gradient 0 7 to build/tests/out/bench_plot.png')"
fi
