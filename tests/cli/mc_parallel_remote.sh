# scripts/kinestat-parallel -S: the shards on "other machines"
# through GNU parallel's own remote machinery (its perl worker, rsync for
# --transferfile and --return, --cleanup), the remote shell a stand-in for
# ssh that runs each command here, in a directory of its own as the remote
# home.  The vehicle and a doe's design file go there, the rows come back,
# nothing is left there, and the merged rows are the whole run's byte for
# byte (a stand-in that needs no ssh server; tests/cli/parallel_ssh.sh runs
# the same against a real one).
. tests/lib.sh
need parallel rsync perl
scratch mc_parallel_remote
D=$T
P=scripts/kinestat-parallel
mkdir -p $D/home
cat > $D/ssh <<'SH'
#!/bin/sh
# ssh [OPTION...] HOST [--] COMMAND: COMMAND run here, in $KS_REMOTE_HOME/HOST, the host's home,
# with the HOME and SHELL that sshd gives a login (parallel's remote worker
# runs each job with $SHELL; CI runs the tests with no SHELL set;
# KS_REMOTE_SHELL= gives a host whose login has none); the options, each
# in [], to the log opts.log
opts=
while [ $# -gt 0 ]; do
  case $1 in
    -[bcDEeFIiJLlmOopQRSWw]) opts="$opts[$1] [$2] "; shift 2 ;;
    -*) opts="$opts[$1] "; shift ;;
    *) break ;;
  esac
done
host=$1; shift
[ "${1:-}" = -- ] && shift
printf '%s: %s\n' "$host" "$*" >> "$KS_REMOTE_HOME/../ssh.log"
printf '%s: %s(in %s)\n' "$host" "$opts" "$PWD" >> "$KS_REMOTE_HOME/../opts.log"
mkdir -p "$KS_REMOTE_HOME/$host" && cd "$KS_REMOTE_HOME/$host" && HOME=$PWD SHELL=${KS_REMOTE_SHELL-/bin/sh} exec sh -c "$*"
SH
chmod +x $D/ssh
export PARALLEL_SSH=$D/ssh KS_REMOTE_HOME=$D/home
MC='mc 120 seed=5 quantities=roll,K_FL'
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv"
# 6 shards, 3 at once on each host: the jobs on one host each in a directory
# of their own (one's cleanup must not take another's vehicle file)
expect_exit 0 timeout 120 sh $P -n 6 -S 3/hostA -S 3/hostB --kinestat $KSABS -v $V -o $D/remote.csv "$MC"
cmp -s $D/remote.csv $D/whole.csv || fail "6 shards on two remote hosts differ from the whole run: $(err | tail -3)"
grep -Eq '^  mean +3\.05' /tmp/ks_out.$$ || fail "the summary after the remote mc: no mean roll near 3.05 deg: $(out | head -20)"
[ -z "$(find $D/home -type f)" ] || fail "files left on the remote hosts: $(find $D/home -type f)"
grep -q 'rsync --server' $D/ssh.log || fail "no file went through rsync: $(head -c 300 $D/ssh.log)"
grep -q "^host[AB]: .*shard\.[1-6]\.csv" $D/ssh.log || fail "no shard's rows came back from a host"
grep -q '^hostA: ' $D/ssh.log && grep -q '^hostB: ' $D/ssh.log || fail "the shards did not go to both hosts"
# a doe with its design file, which goes to the host under the name the shards use there
cat > $D/design.lua <<'LUA'
return { factors = { { "front.N3.z", 650, 700, 10 } }, quantities = { "K_FL" } }
LUA
expect_exit 0 $KS -v $V -e "doe $D/design.lua rows=$D/doe.jsonl"
: > $D/ssh.log
expect_exit 0 timeout 120 sh $P -n 2 -S hostA --kinestat $KSABS -v $V -o $D/rdoe.jsonl "doe $D/design.lua"
cmp -s $D/rdoe.jsonl $D/doe.jsonl || fail "a doe's 2 shards on a remote host differ from the whole run: $(err | tail -3)"
[ "$(wc -l < $D/rdoe.jsonl)" = 6 ] || fail "the remote doe: $(wc -l < $D/rdoe.jsonl) rows, want 6"
grep -q 'design\.lua' $D/ssh.log || fail "the design file did not go to the host"
[ -z "$(find $D/home -type f)" ] || fail "files left on the remote host after the doe: $(find $D/home -type f)"
# an ssh command given with the machine (-S 'ssh -p 2222 host'): its words
# reach it as they are, one argument each, quotes and all, for the jobs and
# for rsync alike, run from the directory the script was called in (a
# relative ./ssh); beside shards run here (-S :)
mkdir -p "$D/it's here"
cp $D/ssh "$D/it's here/ssh"
: > $D/ssh.log; : > $D/opts.log
top=$(pwd)
cd "$D/it's here"
expect_exit 0 timeout 120 sh "$top/$P" -n 4 -S "2/./ssh -p 2222 -o User=o'brien\"x hostB" -S 2/: --kinestat $KSABS \
  -v "$VABS" -o $D/list.csv "$MC"
cd "$top"
cmp -s $D/list.csv $D/whole.csv || fail "4 shards on a host reached by 'ssh -p 2222 ...' and here differ from the whole run: $(err | tail -3)"
[ -s $D/opts.log ] && ! grep -v "^hostB: \[-p\] \[2222\] \[-o\] \[User=o'brien\"x\] (in $D/it's here)\$" $D/opts.log ||
  fail "the ssh command's words did not reach it one by one: $(sort -u $D/opts.log | head -3)"
grep -q '^hostB: rsync --server' $D/ssh.log && grep -q '^hostB: .*shard\.[1-4]\.csv' $D/ssh.log ||
  fail "no file went to or came back from hostB: $(head -c 300 $D/ssh.log)"
[ -z "$(find $D/home -type f)" ] || fail "files left on hostB: $(find $D/home -type f)"
# a host that cannot run kinestat: the shard's failure is said, no rows file
expect_exit 1 timeout 120 sh $P -n 2 -S hostA --kinestat /nonexistent/kinestat -v $V -o $D/bad.csv "$MC"
expect_err_match 'a shard failed'
[ -e $D/bad.csv ] && fail "a failed remote run left $D/bad.csv"
# a host whose worker cannot start the job (no login shell): parallel ends
# well and no rows come back, which is said, and no rows file is written
expect_exit 1 env KS_REMOTE_SHELL= timeout 120 sh $P -n 2 -S hostA --kinestat $KSABS -v $V -o $D/noshell.csv "$MC"
expect_err_match 'shard 1/2 ended without its rows \(did kinestat run on its host\? parallel runs it with the \$SHELL of the host\)$'
[ -e $D/noshell.csv ] && fail "a run whose rows did not come back left $D/noshell.csv"
finish
