# doe's messages give doe's usage as the command table spells it (help doe,
# kinestat.commands.doe.usage), not a hand-written one, so
# the two cannot drift apart.
. tests/lib.sh
u=$($KS -e 'local _ = io.write(kinestat.commands.doe.usage)')
[ -n "$u" ] || fail "no usage of doe in kinestat.commands"
case $u in "doe FILE.lua|POINT.AXIS FROM TO STEP... [lhs=N]"*) ;; *) fail "doe's usage reads: $u";; esac
lit=$(printf '%s\n' "$u" | sed 's/[][\.*^$(){}+?|]/\\&/g')
expect_exit 1 $KS -v $V -e 'doe'
expect_err_match "^kinestat: doe: the design is missing; usage: $lit$"
expect_exit 1 $KS -v $V -e 'doe front.N3.z 650 700'
expect_err_match "^kinestat: doe: front\.N3\.z: STEP is missing \(it may be left out with lhs=N only\); usage: $lit$"
expect_exit 1 $KS -v $V -e 'doe front.N3.z 650'
expect_err_match "^kinestat: doe: front\.N3\.z wants FROM TO STEP after it; usage: $lit$"
finish
