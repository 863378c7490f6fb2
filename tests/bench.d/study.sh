# study.sh - whole processes of the studies on every core (sourced by
# tests/bench.sh: proc_ms): mc 100000 (target 10 s on this machine's 2
# cores), a sens over every coordinate, a doe of 1000 variants, and the
# same mc 20000 on 1 and on all cores (how far the threads scale).
printf '%-48s %12s ms     (target 10000 ms on 2 cores)\n' "process: kinestat -e 'mc 100000' ($(nproc) cores)" \
  "$(proc_ms 1 build/kinestat -v vehicles/zhou2020.lua -e 'mc 100000')"
printf '%-48s %12s ms     (target -)\n' "process: kinestat -e 'mc 20000 threads=1'" \
  "$(proc_ms 1 build/kinestat -v vehicles/zhou2020.lua -e 'mc 20000 threads=1')"
printf '%-48s %12s ms     (target -)\n' "process: kinestat -e 'mc 20000' ($(nproc) cores)" \
  "$(proc_ms 1 build/kinestat -v vehicles/zhou2020.lua -e 'mc 20000')"
printf '%-48s %12s ms     (target -)\n' "process: kinestat -e 'sens roll' (168 solves)" \
  "$(proc_ms 5 build/kinestat -v vehicles/zhou2020.lua -e 'sens roll')"
printf '%-48s %12s ms     (target -)\n' "process: doe of 1000 variants (roll, K)" \
  "$(proc_ms 1 build/kinestat -v vehicles/zhou2020.lua -e 'doe front.N3.z 650 695 5 rear.N3.x -1500 -1401 1 quantities=roll,K_FL,K_RL rows=/dev/null')"
