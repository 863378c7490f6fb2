# mc and doe at the assembled position (keep=parts, the default) under GNU
# parallel (scripts/kinestat-parallel): the merged rows of 3 shards are the
# whole in-process run's byte for byte, and so are a doe's.
. tests/lib.sh
need parallel bash
scratch tol_parallel
D=$T
PK="sh scripts/kinestat-parallel --kinestat $KSABS"
MC='mc 40 tol=1 seed=9 quantities=toe_FL,camber_FL,caster_FL,kpi_FL,rc_height_front'
W='doe FL.N7.y 368 372 1 FL.N92.x 1333 1335 1 quantities=toe_FL,camber_FL'
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv" -e "$W rows=$D/doe.csv"
head -n 1 $D/whole.csv | grep -q ',d_FL_N6-N7_l_mm,' || fail "not the assembled model's columns: $(head -c 300 $D/whole.csv)"
expect_exit 0 timeout 120 $PK -n 3 -j 2 -v $V -o $D/par.csv "$MC"
cmp -s $D/par.csv $D/whole.csv || fail "3 shards of mc keep=parts under parallel differ from the whole run"
expect_exit 0 timeout 120 $PK -n 3 -v $V -o $D/pdoe.csv "$W"
cmp -s $D/pdoe.csv $D/doe.csv || fail "3 shards of a doe keep=parts under parallel differ"
finish
