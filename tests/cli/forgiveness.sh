# Forgiveness: a mistyped command is said to be one, with the
# command it most likely meant, once, in -e, a pipe and Lua alike (and so a
# mistyped word, quantity or option key); British
# and American spellings are the same command; a bare word that is neither
# a command nor a Lua value is an error (exit status 1), not a silent nil.
. tests/lib.sh
scratch forgive
export KINESTAT_INIT=
# once ERR: the message shows exactly once on stderr, and nothing else does
once() { n=$(grep -Ec -- "$1" /tmp/ks_err.$$); [ "$n" = 1 ] || fail "/$1/ printed $n times: $(err)"
  [ "$(wc -l < /tmp/ks_err.$$)" = 1 ] || fail "more than the one message: $(err)"; }
mean="unknown command 'cornr'; did you mean 'corner'\?"
expect_exit 1 "$KS" "$V" -e 'cornr 3'
once "^kinestat: $mean"
expect_exit 1 "$KS" "$V" -e 'cornr'
once "^kinestat: $mean"
# a pipe (the workbench's line mode) says the same, once, and goes on
printf 'cornr 3\ncorner 3\n' > "$T/in"
expect_exit 1 "$KS" "$V" < "$T/in"
once "^kinestat: $mean"
expect_out_match '^roll +3\.0526 +deg'
# the start of a command, a swap of two letters, a word far from any
expect_exit 1 "$KS" "$V" -e 'analzye 3'
once "did you mean 'analyze'"
expect_exit 1 "$KS" "$V" -e 'swep ay 0 1 1'
once "did you mean 'sweep'"
expect_exit 1 "$KS" "$V" -e 'frobnicate'
once "'frobnicate' is no command \(help lists them\) and no Lua value"
expect_exit 1 "$KS" "$V" -e 'frobnicate 3'
once "'frobnicate' is no command either"
expect_exit 1 "$KS" "$V" -e 'help cornr'
once "help: unknown command 'cornr'; did you mean 'corner'"
# British spellings run the command itself; help names them
expect_exit 0 "$KS" "$V" -e 'analyse 3'
expect_out_match '^roll q4 +3\.0445 +deg'
expect_exit 0 "$KS" "$V" --json -e 'optimise strut front'
expect_out_match '"K_after":29\.19'
expect_exit 0 "$KS" "$V" -e 'help analyze'
expect_out_match '^also spelled +analyse$'
# a Lua value still prints, a Lua statement still runs
expect_exit 0 "$KS" "$V" -e 'x = 21' -e 'x * 2'
expect_out_match '^42$'
expect_exit 0 "$KS" "$V" -e 'math.pi'
expect_out_match '^3\.14159'
# a wrong option of a form: one message naming the word and what applies
expect_exit 1 "$KS" "$V" -e 'plot geometry maxiter=3'
once "^kinestat: plot geometry: unknown option 'maxiter=3' \(accepted: "
# a mistyped word, quantity or option key: the one it most likely meant,
# then what is accepted; a word far from every one, or of under three
# letters, gets no guess
expect_exit 1 "$KS" "$V" -e 'corner 3 model=lnkage'
once "^kinestat: corner: unknown model 'lnkage'; did you mean 'linkage'\? \(accepted: paper, linkage\); usage: corner AY"
expect_exit 1 "$KS" "$V" -e 'corner 3 maxitr=5'
once "^kinestat: corner: unknown option 'maxitr=5'; did you mean 'maxiter='\? \(accepted: ax=, model=, bias=, drive=, brakes=, gravity=, check, maxiter=, history\)$"
expect_exit 1 "$KS" "$V" -e 'opt strut frnt'
once "^kinestat: opt strut: unknown axle 'frnt'; did you mean 'front'\? \(accepted: front, rear, both\)"
expect_exit 1 "$KS" "$V" -e 'mc 10 quantities=K_FL,whel_load_FL'
once "^kinestat: mc: unknown quantity 'whel_load_FL'; did you mean 'wheel_load_FL'\? \(accepted: roll, "
expect_exit 1 "$KS" "$V" -e 'plot rol'
once "^kinestat: plot: unknown chart 'rol'; did you mean 'roll'\? \(accepted: roll, springs"
expect_exit 1 "$KS" "$V" -e 'sweep front.N3 w 600 700 10'
once "^kinestat: sweep: unknown axis 'w' \(accepted: x, y, z\)"
expect_exit 1 "$KS" "$V" -e 'corner 3 model=adams'
once "^kinestat: corner: unknown model 'adams' \(accepted: paper, linkage\)"
# two words as near (K_FL, K_FR): no guess; a swap in capitals is a swap;
# a flag's key gets the flag
expect_exit 1 "$KS" "$V" -e 'sens K_FX'
once "^kinestat: sens: unknown quantity 'K_FX' \(accepted: roll, "
expect_exit 1 "$KS" "$V" -e 'plot ORLL'
once "^kinestat: plot: unknown chart 'ORLL'; did you mean 'roll'\? "
expect_exit 1 "$KS" "$V" -e 'corner 3 chek=on'
once "^kinestat: corner: unknown option 'chek=on'; did you mean 'check'\? \(accepted: "
# a hardpoint (by its paper name or its alias) and an axle or corner
expect_exit 1 "$KS" "$V" -e 'set front.tie_rod_outr 1220 702.5 336.8'
once "^kinestat: set front\.tie_rod_outr: unknown hardpoint 'tie_rod_outr'; did you mean 'tie_rod_outer'\? \(a double wishbone has "
expect_exit 1 "$KS" "$V" -e 'set frnt.N3 dz=1'
once "^kinestat: set: unknown axle or corner 'frnt' in 'frnt\.N3'; did you mean 'front'\? \(accepted: front, rear"
expect_exit 1 "$KS" "$V" -e 'sweep front.N99 z 600 700 10'
once "^kinestat: sweep front\.N99: unknown hardpoint 'N99' \(a double wishbone has "
finish
