# synth.sh - hardpoint synthesis as whole processes on every core (sourced
# by tests/bench.sh: proc_ms): one point and one target at the design
# position (target 50 ms, the process's start included), and three
# coordinates with two curve targets over 9 steps of wheel travel (target
# 2 s on this machine's 2 cores).  build/tests/bench_synth times the same
# searches inside one process on one core.
printf '%-48s %12s ms     (target 50 ms)\n' "process: opt N7.z, bump steer 0" \
  "$(proc_ms 10 build/kinestat -v vehicles/zhou2020.lua -e 'opt points=front.N7.z targets=bump_steer_FL=0')"
printf '%-48s %12s ms     (target 2000 ms on 2 cores)\n' "process: opt 3 coords, 2 curves x 9 ($(nproc) cores)" \
  "$(proc_ms 3 build/kinestat -v vehicles/zhou2020.lua -e 'opt points=front.N7.yz,front.N6.z targets=bump_steer_FL=0,camber_gain_FL=-0.02 over=travel -40 40 10')"
