# scripts/kinestat-parallel's output (-o, and --merge's OUT): a name with
# " and \ is read back by the summary after the merge; a symbolic link's
# target is written and the link stays (the old file's mode kept); a link
# to nothing, a directory are refused before any shard runs; and when the
# merged rows cannot be written (a full disk, a file size limit) the
# message says which file and why, the old file is as it was, and no file
# is left beside it.
. tests/lib.sh
need parallel
scratch parallel_output
D=$T
P=scripts/kinestat-parallel
PK="sh $P --kinestat $KSABS"
MC='mc 60 seed=4 quantities=roll,K_RL'
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv" -e "mc summary $D/whole.csv"
out | sed -n '/^rows of/,$p' | tail -n +2 > $D/whole.stats
grep -Eq '^  mean +3\.05' $D/whole.stats || fail "the whole run: no mean roll near 3.05 deg: $(head -5 $D/whole.stats)"
# leftovers DIR: the files that kinestat-parallel would leave beside its output
leftovers() { ls -A "$1" | grep kinestat-parallel; }

# a name with a blank, " and \ (\q: no escape of echo, which prints the messages)
name="$D/a \"q\" b\\q.csv"
expect_exit 0 timeout 120 $PK -n 2 -v $V -o "$name" "$MC"
cmp -s "$name" $D/whole.csv || fail "the rows merged into a name with \" and \\ differ from the whole run"
out | sed -n '/^rows of/,$p' | tail -n +2 > $D/q.stats
cmp -s $D/q.stats $D/whole.stats || fail "the summary of the name with quotes: $(err | head -3) $(diff $D/q.stats $D/whole.stats | head -5)"
out | grep -qF "rows of                          $name" || fail "the summary is not of the name with quotes: $(out | head -1 | tr '\\' /)"

# a symbolic link: its target written, the link kept, and the target's mode
mkdir $D/sub
printf 'old\n' > $D/sub/target.csv
chmod 640 $D/sub/target.csv
ln -s sub/target.csv $D/link.csv
expect_exit 0 timeout 120 $PK -n 2 -v $V -o $D/link.csv "$MC"
[ -L $D/link.csv ] || fail "-o a symbolic link: the link was replaced by a file"
cmp -s $D/sub/target.csv $D/whole.csv || fail "-o a symbolic link: its target does not hold the merged rows"
[ "$(mode $D/sub/target.csv)" = 640 ] || fail "-o a symbolic link: its target's mode is $(mode $D/sub/target.csv), not 640"
[ -z "$(leftovers $D)$(leftovers $D/sub)" ] || fail "left beside the output: $(leftovers $D) $(leftovers $D/sub)"
ln -s nowhere.csv $D/dangling.csv
expect_exit 1 $PK -n 2 -v $V -o $D/dangling.csv "$MC"
expect_err_match "^kinestat-parallel: cannot write '$D/dangling.csv': it is a symbolic link to a file that does not exist$"
[ -e $D/nowhere.csv ] && fail "a link to nothing: $D/nowhere.csv was written"
mkdir $D/dir.csv
expect_exit 1 $PK -n 2 -v $V -o $D/dir.csv "$MC"
expect_err_match "^kinestat-parallel: cannot write '$D/dir.csv': it is not a regular file \(nothing was written\)$"
expect_exit 1 $PK -n 2 -v $V -o $D/nodir/x.csv "$MC"
expect_err_match "^kinestat-parallel: cannot write '$D/nodir/x.csv': cannot create a file beside it: "
# --merge of shards run by hand, into a link
for k in 1 2 3 4; do expect_exit 0 $KS -v $V --shard $k/4 -e "$MC rows=$D/h$k.csv"; done
rm -f $D/sub/target.csv; printf 'old\n' > $D/sub/target.csv
expect_exit 0 sh $P --merge $D/link.csv $D/h1.csv $D/h2.csv $D/h3.csv $D/h4.csv
[ -L $D/link.csv ] && cmp -s $D/sub/target.csv $D/whole.csv || fail "--merge into a symbolic link: the link or its target is wrong"

# a file size limit (ulimit -f, SIGXFSZ ignored: the write fails with EFBIG)
# that takes each shard's rows but not the merged ones: in blocks of 512
# bytes (dash; bash counts 1024, and then too the merged rows do not fit)
big=0
for k in 1 2 3 4; do s=$(wc -c < $D/h$k.csv); [ "$s" -gt "$big" ] && big=$s; done
limit=$((big * 3 / 2 / 512 + 1))
whole=$(wc -c < $D/whole.csv)
[ "$whole" -gt $((limit * 1024)) ] || fail "the test's limit ($limit blocks) would take the merged rows ($whole bytes)"
mkdir $D/lim
printf 'old rows\n' > $D/lim/all.csv
# limited CMD...: CMD under the limit
limited() { (trap '' XFSZ; ulimit -f "$limit" && exec "$@"); }
expect_exit 1 limited timeout 120 $PK -n 4 -v $V -o $D/lim/all.csv "$MC"
expect_err_match "^kinestat-parallel: cannot write '$D/lim/all.csv': File too large \(it is as it was: nothing was written; the shards' rows are kept in [^ ]+: kinestat-parallel --merge '$D/lim/all.csv'( '[^']+/shard\.[1-4]\.csv'){4}\)$"
[ "$(cat $D/lim/all.csv)" = 'old rows' ] || fail "a merge that could not be written changed the old file: $(head -c 100 $D/lim/all.csv)"
[ -z "$(leftovers $D/lim)" ] || fail "a merge that could not be written left $(leftovers $D/lim)"
# the shards' rows kept: the command the message gives merges them, once there is room
again=$(sed -n "s/.*the shards' rows are kept in [^ ]*: kinestat-parallel \(--merge .*\))$/\1/p" /tmp/ks_err.$$)
kept_dir=$(sed -n "s/.*the shards' rows are kept in \([^ ]*\): .*/\1/p" /tmp/ks_err.$$)
if [ -n "$again" ] && [ -d "$kept_dir" ]; then
  eval "set -- $again"
  expect_exit 0 sh $P "$@"
  cmp -s $D/lim/all.csv $D/whole.csv || fail "the kept shards merged again are not the unsharded rows"
  rm -rf -- "$kept_dir"
else
  fail "the shards' rows were not kept after the failed merge: '$again' '$kept_dir'"
fi
printf 'old rows\n' > $D/lim/all.csv
expect_exit 1 limited sh $P --merge $D/lim/all.csv $D/h1.csv $D/h2.csv $D/h3.csv $D/h4.csv
expect_err_match "^kinestat-parallel: cannot write '$D/lim/all.csv': File too large \(it is as it was: nothing was written\)$"
[ "$(cat $D/lim/all.csv)" = 'old rows' ] && [ -z "$(leftovers $D/lim)" ] || fail "--merge that could not be written: $(ls -A $D/lim)"

# a full disk: a tmpfs of 32 KiB (root only, where mounts are allowed)
if [ "$(id -u)" = 0 ] && mkdir $D/full && mount -t tmpfs -o size=32k tmpfs $D/full 2> /dev/null; then
  trap 'umount $D/full; rm -rf "$T"' EXIT
  printf 'old rows\n' > $D/full/all.csv
  expect_exit 1 timeout 120 $PK -n 4 -v $V -o $D/full/all.csv "$MC"
  expect_err_match "^kinestat-parallel: cannot write '$D/full/all.csv': No space left on device \(it is as it was: nothing was written; the shards' rows are kept in "
  rm -rf -- "$(sed -n "s/.*the shards' rows are kept in \([^ ]*\): .*/\1/p" /tmp/ks_err.$$)"
  [ "$(cat $D/full/all.csv)" = 'old rows' ] || fail "a full disk: the old file changed: $(head -c 100 $D/full/all.csv)"
  [ -z "$(leftovers $D/full)" ] || fail "a full disk: left $(leftovers $D/full)"
  [ "$(df -k $D/full | awk 'NR == 2 { print $3 }')" -le 4 ] || fail "a full disk: space still taken: $(df -k $D/full | tail -1)"
else
  echo "note: no tmpfs could be mounted (not root, or mounts not allowed): the full disk is the file size limit's only"
fi
finish
