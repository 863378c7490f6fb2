# scripts/kinestat-parallel takes what it is given as it is: GNU parallel
# expands {} and {= perl =} in its command line and runs an -S's ssh command
# through a shell, so none of the user's text may reach either.  A vehicle
# file, a kinestat and a temporary directory whose names hold {} are used as
# named by every shard (not car1.lua in shard 1: another vehicle, and an
# exit 0), and so a design file in a directory named with a blank, quotes
# and {}; a {= perl =} in the command is kinestat's text, not code; an -S
# is a machine and an ssh command's words, each one argument, never shell.
. tests/lib.sh
need parallel
scratch parallel_inputs
D=$T
P=scripts/kinestat-parallel
MC='mc 40 seed=2 quantities=roll,K_FL'
# car{}.lua, and the cars car1.lua and car2.lua that parallel would make of
# it, whose front strut top is 20 mm higher (another K_FL)
cp $V "$D/car{}.lua"
for k in 1 2; do
  sed 's/N3 = {1401.5, 420, 672}/N3 = {1401.5, 420, 692}/' $V > "$D/car$k.lua"
done
cmp -s $V "$D/car1.lua" && fail "car1.lua is the same car as car{}.lua"
expect_exit 0 $KS -v "$D/car{}.lua" -e "$MC rows=$D/whole.csv"
expect_exit 0 $KS -v "$D/car1.lua" -e "$MC rows=$D/car1.csv"
cmp -s $D/whole.csv $D/car1.csv && fail "car1.lua's rows are car{}.lua's: the test could not tell them apart"
expect_exit 0 timeout 120 sh $P --kinestat $KSABS -n 2 -v "$D/car{}.lua" -o $D/par.csv "$MC"
cmp -s $D/par.csv $D/whole.csv || fail "2 shards of car{}.lua differ from its whole run (another car in a shard?)"
# and a kinestat, and a temporary directory, named with {} and quotes
ln -s "$KSABS" "$D/ks{}"
mkdir "$D/tmp{} 'a\"b"
expect_exit 0 env TMPDIR="$D/tmp{} 'a\"b" timeout 120 sh $P --kinestat "$D/ks{}" -n 2 -v "$D/car{}.lua" -o $D/par2.csv "$MC"
cmp -s $D/par2.csv $D/whole.csv || fail "2 shards by ks{} in tmp{}... differ from the whole run: $(err | tail -3)"
[ -z "$(ls -A "$D/tmp{} 'a\"b")" ] || fail "left in the temporary directory: $(ls -A "$D/tmp{} 'a\"b")"
# doe FILE.lua named from a directory whose name has a blank, quotes and {}:
# the shards get its absolute path as one word of kinestat's
dir="$D/my \"designs\" {}"
mkdir "$dir"
cat > "$dir/d{}.lua" <<'LUA'
return { factors = { { "front.N3.z", 650, 700, 25 } }, quantities = { "K_FL" } }
LUA
kword=$(printf '%s' "$dir/d{}.lua" | sed 's/[\\"]/\\&/g')
expect_exit 0 $KS -v $V -e "doe \"$kword\" rows=$D/design.csv"
[ "$(wc -l < $D/design.csv)" = 4 ] || fail "the design's doe: $(wc -l < $D/design.csv) lines, want 3 variants and the header"
top=$(pwd)
cd "$dir"
expect_exit 0 timeout 120 sh "$top/$P" --kinestat $KSABS -n 2 -v "$VABS" -o "$D/pdesign.csv" 'doe d{}.lua'
cd "$top"
cmp -s $D/pdesign.csv $D/design.csv || fail "2 shards of doe d{}.lua in a directory with quotes differ from the whole run: $(err | tail -3)"
# {= perl =} in the command: kinestat's words (an unknown quantity), no code run
expect_exit 1 timeout 120 sh $P --kinestat $KSABS -n 2 -v $V -o $D/perl.csv \
  "mc 10 quantities=roll{= system(\"touch\", \"$D/perl_ran\"); \$_=\"\" =}"
expect_err_match "unknown quantity 'roll\{='"
[ -e $D/perl_ran ] && fail "the {= perl =} in the command ran"
[ -e $D/perl.csv ] && fail "a failed run wrote $D/perl.csv"
# -S ': touch FILE': no machine named /path, and nothing run (parallel
# took the words after : for the job: touch FILE -- ... ran)
expect_exit 1 timeout 120 sh $P --kinestat $KSABS -n 2 -v $V -o $D/s.csv -S ": touch $D/s_ran" "$MC"
expect_err_match "^kinestat-parallel: -S ': touch $D/s_ran': '$D/s_ran' is not a machine \(\[USER@\]HOST\[:PORT\], or : for this one\)$"
expect_exit 1 timeout 120 sh $P --kinestat $KSABS -n 2 -v $V -o $D/s.csv -S ": touch $D/s_ran --" "$MC"
expect_err_match "^kinestat-parallel: -S ': touch $D/s_ran --': '--' is not a machine"
[ -e $D/s_ran ] && fail "-S ': touch FILE --' ran touch"
# an ssh command is words, not shell: 'ssh;touch$IFS/FILE' is one program's name
expect_exit 1 timeout 120 sh $P --kinestat $KSABS -n 2 -v $V -o $D/s.csv -S "1/ssh;touch\$IFS$D/s2_ran host" "$MC"
expect_err_match 'a shard failed'
[ -e $D/s2_ran ] && fail "the ssh command of an -S was run by a shell"
# machines that are not machines, and numbers that are not numbers
for s in '-oProxyCommand=x' 'ssh host;x' 'ssh ..' 'a@b@c' 'user:pw@host' 'host:' 'host:22x' 'ssh :' '@grp/host' '0/host' ''; do
  expect_exit 1 sh $P --kinestat $KSABS -n 2 -v $V -o $D/s.csv -S "$s" "$MC"
  expect_err_match "^kinestat-parallel: -S '"
done
expect_exit 1 sh $P --kinestat $KSABS -n 2 -j '{= 1 =}' -v $V -o $D/s.csv "$MC"
expect_err_match "^kinestat-parallel: -j \{= 1 =\}: the number of shards run at once must be a whole number >= 1$"
expect_exit 1 sh $P --kinestat $KSABS -n 00 -v $V -o $D/s.csv "$MC"
expect_err_match "^kinestat-parallel: -n 00: the number of shards must be a whole number >= 1$"
[ -e $D/s.csv ] && fail "a refused run wrote $D/s.csv"
finish
