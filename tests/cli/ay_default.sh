# The current AY (ay_current in src/cmd/ay_sweep.c: ay=, else the last
# corner's, else 3 m/s^2) is what each command that takes it uses, and its
# help text (the command's entry in the man page) says so: every file that
# calls ay_current is one of the commands below, each of whose help states
# the default; without a corner each record's AY is 3, after corner 2.5 it
# is 2.5, and ay= (or the AY word) wins; compare's roll at the default is
# corner 3's.
. tests/lib.sh
cmds="sweep sens mc doe compare opt"
for f in $(grep -l 'ay_current(' src/*/*.c); do
  case $f in
    src/cmd/ay_sweep.c|src/cmd/cmd_sweep.c|src/cmd/cmd_sens.c|src/cmd/cmd_mc.c|src/cmd/cmd_doe.c|src/cmd/cmd_whatif.c|src/cmd/cmd_synth.c) ;;
    *) fail "$f calls ay_current: state the default AY in its command's help and name it here" ;;
  esac
done
for c in $cmds; do
  h=$("$KS" -e "help $c" 2>&1 | tr -s ' \n' '  ')
  case $h in
    *"last corner"*"else 3 m/s^2"*) ;;
    *) fail "help $c does not state the default AY (the last corner's, else 3 m/s^2): $h" ;;
  esac
done
ays() { "$KS" --json "$@" "$V" 2>&1 | sed -n 's/^{.*"ay":\([0-9.e+-]*\).*/\1/p' | tr '\n' ' '; }
got=$(ays -e 'sens roll top=1' -e 'mc 4 quantities=roll' -e 'doe front.N3.z 650 660 10 quantities=roll' \
  -e 'sweep front.N3 z 650 660 10' -e baseline -e compare)
[ "$got" = "3 3 3 3 3 " ] || fail "without a corner the AY is 3 m/s^2: $got"
got=$(ays -e 'corner 2.5' -e 'sens roll top=1' -e 'mc 4 quantities=roll' -e 'doe front.N3.z 650 660 10 quantities=roll' \
  -e 'sweep front.N3 z 650 660 10' -e baseline -e compare)
[ "$got" = "2.5 2.5 2.5 2.5 2.5 2.5 " ] || fail "after corner 2.5 the AY is 2.5 m/s^2 (corner's own, then each command's): $got"
got=$(ays -e 'corner 2.5' -e 'sens roll 1 top=1' -e 'mc 4 quantities=roll ay=1' -e 'doe front.N3.z 650 660 10 quantities=roll ay=1' \
  -e 'sweep front.N3 z 650 660 10 ay=1' -e baseline -e 'compare 1')
[ "$got" = "2.5 1 1 1 1 1 " ] || fail "the AY given wins over the last corner's: $got"
roll3=$("$KS" --json -e 'corner 3' "$V" | sed -n 's/.*"roll_deg":\([0-9.e+-]*\).*/\1/p' | head -1)
rollc=$("$KS" --json -e baseline -e compare "$V" | sed -n 's/.*"roll":{"baseline":\([0-9.e+-]*\),.*/\1/p')
[ -n "$roll3" ] && [ "$roll3" = "$rollc" ] || fail "compare's roll at the default AY is not corner 3's: $rollc, $roll3"
finish
