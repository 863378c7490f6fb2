# set honours the selection: after `select front` (the dashboard's
# selection), `set strut_upper dz=20` moves front.strut_upper (both sides,
# the right mirrored), after `select FL` only FL's; a part named bare
# (tyre_rate) is the selection's too; without a selection (batch, -e) a bare
# name is refused as before, the model unchanged.  The figures: the paper's
# N3 (1401.5, 420, 672) mm, from the vehicle file, plus 20 in z.
. tests/lib.sh
scratch set_selection

# no selection: the same refusal as ever
expect_exit 1 $KS -v $V -e 'set strut_upper dz=20'
expect_err_match "^kinestat: set: POINT must be AXLE_OR_CORNER\.POINT \(e\.g\. front\.N3\), not 'strut_upper'$"

n3=$(sed -n 's/^ *N3 = {\([-0-9.]*\), *\([-0-9.]*\), *\([-0-9.]*\)}.*/\1 \2 \3/p' $V | head -1)
[ "$n3" = "1401.5 420 672" ] || fail "the vehicle file's N3 is '$n3'"
set -- $n3
z=$(echo "$3 + 20" | bc)

# select front: both sides move, the right mirrored
expect_exit 0 $KS -v $V --json -e 'select front' -e 'set strut_upper dz=20' -e 'show hardpoints'
expect_out_match "\"changed\":\"set front\\.strut_upper dz=20 \\(to $1 $2 $z\\)\""
expect_out_match "\"FL\":\\{[^}]*\"N3\":\\[$1,$2,$z\\]"
expect_out_match "\"FR\":\\{[^}]*\"N3\":\\[$1,-$2,$z\\]"

# select FL: only FL moves
expect_exit 0 $KS -v $V --json -e 'select FL' -e 'set N3 dz=20' -e 'show hardpoints'
expect_out_match "\"FL\":\\{[^}]*\"N3\":\\[$1,$2,$z\\]"
expect_out_match "\"FR\":\\{[^}]*\"N3\":\\[$1,-$2,$3\\]"

# undo takes it back; a qualified name still names its own axle
expect_exit 0 $KS -v $V --json -e 'select FL' -e 'set strut_upper dz=20' -e 'undo' -e 'set RL.N3 dz=1' -e 'show hardpoints'
expect_out_match "\"FL\":\\{[^}]*\"N3\":\\[$1,$2,$3\\]"
expect_out_match '"changed":"set RL\.N3 dz=1 '

# a part named bare: the selected axle's tyre rate
expect_exit 0 $KS -v vehicles/elastic_zhou2020.lua -e 'select rear' -e 'set tyre_rate 250'
expect_out_match '^changed +set rear\.tyre_rate 250$'
# a bare name that is no point of the selection: the grammar's message, naming it
expect_exit 1 $KS -v $V -e 'select front' -e 'set strut_uper dz=1'
expect_err_match "unknown hardpoint 'strut_uper'.*did you mean 'strut_upper'"
finish
