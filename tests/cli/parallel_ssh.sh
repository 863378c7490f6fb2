# scripts/kinestat-parallel -S against a real OpenSSH server: sshd started
# here on 127.0.0.1, at a free port, with a host key and a user key made for
# the test, is the second machine (its login's home a folder of the test:
# SetEnv HOME and a ForceCommand that starts each command there, with the
# login's own $SHELL, as a login would).  Shards run there and here at
# once, through `-S 'ssh -F CONFIG -p PORT 127.0.0.1'` (the ssh command's
# words) and through parallel's own HOST:PORT with PARALLEL_SSH; the merged
# rows are the unsharded run's byte for byte; a shard that fails there
# fails the run, says why and writes nothing; nothing is left there; and
# the server is stopped at the end, whatever the end (trap), which the
# test checks.  Where sshd is not installed the test is skipped
# (scripts/install-deps installs Debian's openssh-server).
. tests/lib.sh
PATH=$PATH:/usr/sbin:/sbin
need parallel rsync perl ssh ssh-keygen sshd
scratch parallel_ssh
D=$T
P=scripts/kinestat-parallel
# sshd is started by its absolute path (it runs itself again for each
# login): need found it on the PATH, here is where
sshd=
for d in $(printf '%s' "$PATH" | tr ':' ' '); do
  case $d in /*) [ -x "$d/sshd" ] && { sshd=$d/sshd; break; } ;; esac
done
[ -n "$sshd" ] || { fail "sshd is on the PATH in no absolute directory: $PATH"; finish; exit; }
mkdir $D/home $D/keys
ssh-keygen -q -t ed25519 -N '' -C kinestat-test-host -f $D/keys/host < /dev/null
ssh-keygen -q -t ed25519 -N '' -C kinestat-test-user -f $D/keys/user < /dev/null
cp $D/keys/user.pub $D/keys/authorized_keys
# as root, sshd needs its privilege separation directory, which Debian's
# service makes when it starts (an empty directory of root's; left there)
[ "$(id -u)" != 0 ] || [ -d /run/sshd ] || mkdir -m 755 /run/sshd
sshd_pid= watch_pid=
stop_sshd() {
  [ -z "$watch_pid" ] || kill "$watch_pid" 2> /dev/null
  watch_pid=
  [ -n "$sshd_pid" ] || return 0
  kill "$sshd_pid" 2> /dev/null
  wait "$sshd_pid" 2> /dev/null
  sshd_pid=
}
trap 'stop_sshd; rm -rf "$T"' EXIT
trap 'exit 1' HUP INT TERM
# a free port (one the kernel gives, then taken by sshd: another process may
# take it in between, then the next)
free_port() { perl -MIO::Socket::INET -e 'print IO::Socket::INET->new(Listen => 1, LocalAddr => "127.0.0.1", LocalPort => 0)->sockport'; }
port=
for try in 1 2 3 4 5; do
  p=$(free_port)
  cat > $D/sshd_config <<EOF
ListenAddress 127.0.0.1
Port $p
HostKey $D/keys/host
PidFile $D/sshd.pid
AuthorizedKeysFile $D/keys/authorized_keys
StrictModes no
PermitRootLogin prohibit-password
PubkeyAuthentication yes
PasswordAuthentication no
KbdInteractiveAuthentication no
UsePAM no
AllowTcpForwarding no
X11Forwarding no
PrintMotd no
SetEnv HOME=$D/home
ForceCommand cd $D/home && exec "\$SHELL" -c "\$SSH_ORIGINAL_COMMAND"
EOF
  "$sshd" -D -f $D/sshd_config -E $D/sshd.$try.log < /dev/null &
  sshd_pid=$!
  # and should this shell be killed (SIGKILL: no trap runs), a watchdog
  # ends sshd once the shell is gone
  (while kill -0 $$ 2> /dev/null; do sleep 1; done; kill $sshd_pid) < /dev/null > /dev/null 2>&1 &
  watch_pid=$!
  # until it listens or ends (bounded: about 60 s; its log ends lines with \r\n)
  i=0
  while [ $i -lt 600 ] && kill -0 $sshd_pid 2> /dev/null &&
    ! grep -q "^Server listening on 127\.0\.0\.1 port $p\." $D/sshd.$try.log 2> /dev/null; do
    sleep 0.1; i=$((i + 1))
  done
  if grep -q "^Server listening on 127\.0\.0\.1 port $p\." $D/sshd.$try.log; then port=$p; log=$D/sshd.$try.log; break; fi
  stop_sshd
done
[ -n "$port" ] || { fail "sshd did not start: $(cat $D/sshd.*.log | tail -5)"; finish; exit; }
echo "[127.0.0.1]:$port $(cat $D/keys/host.pub)" > $D/keys/known_hosts
cat > $D/ssh_config <<EOF
Host *
  IdentityFile $D/keys/user
  IdentitiesOnly yes
  UserKnownHostsFile $D/keys/known_hosts
  GlobalKnownHostsFile /dev/null
  StrictHostKeyChecking yes
  CheckHostIP no
  UpdateHostKeys no
  BatchMode yes
  PasswordAuthentication no
  ControlMaster no
  ControlPath none
  LogLevel ERROR
EOF
SSH="ssh -F $D/ssh_config -p $port 127.0.0.1"
# the machine: its login's home, and a shell
expect_exit 0 $SSH 'echo "$HOME $PWD $SHELL"'
[ "$(out)" = "$D/home $D/home $(getent passwd "$(id -un)" | cut -d: -f7)" ] ||
  fail "the login over ssh: '$(out)' (stderr: $(err | head -3))"
# a kinestat that says where it runs (here: the temporary directory of
# kinestat-parallel; there: a job's directory under the login's home)
printf '#!/bin/sh\nprintf "%%s %%s\\n" "$PWD" "$4" >> "%s/where"\nexec "%s" "$@"\n' "$D" "$KSABS" > $D/logks
chmod +x $D/logks

MC='mc 120 seed=8 quantities=roll,K_FL'
expect_exit 0 $KS -v $V -e "$MC rows=$D/whole.csv" -e "mc summary $D/whole.csv"
out | sed -n '/^rows of/,$p' | tail -n +2 > $D/whole.stats
# 6 shards, 2 at once there and 2 here (the first four start at once: each
# machine runs two at least)
expect_exit 0 timeout 120 sh $P -n 6 -S "2/$SSH" -S 2/: --kinestat $D/logks -v $V -o $D/mixed.csv "$MC"
cmp -s $D/mixed.csv $D/whole.csv || fail "6 shards over ssh and here differ from the whole run: $(err | tail -3)"
out | sed -n '/^rows of/,$p' | tail -n +2 > $D/mixed.stats
cmp -s $D/mixed.stats $D/whole.stats || fail "the summary after the shards over ssh: $(diff $D/mixed.stats $D/whole.stats | head -5)"
[ "$(grep -c "^$D/home/\.parallel/tmp/[^ ]* [1-6]/6\$" $D/where)" -ge 2 ] ||
  fail "fewer than 2 shards ran over ssh: $(cat $D/where)"
[ "$(grep -vc "^$D/home" $D/where)" -ge 2 ] || fail "fewer than 2 shards ran here: $(cat $D/where)"
[ "$(cut -d' ' -f2 $D/where | sort -n | tr '\n' ' ')" = '1/6 2/6 3/6 4/6 5/6 6/6 ' ] || fail "the shards run: $(cat $D/where)"
grep -q '^Accepted publickey for ' $log || fail "sshd accepted no login: $(tail -5 $log)"
[ -z "$(find $D/home -type f)" ] || fail "files left on the machine: $(find $D/home -type f)"
# parallel's own HOST:PORT and its ssh (PARALLEL_SSH), a doe with its design
# file, JSON lines
cat > $D/design.lua <<'LUA'
return { factors = { { "front.N3.z", 650, 700, 10 }, { "rear.N3.x", -1500, -1400, 50 } }, quantities = { "K_FL" } }
LUA
expect_exit 0 $KS -v $V -e "doe $D/design.lua rows=$D/doe.jsonl"
[ "$(wc -l < $D/doe.jsonl)" = 18 ] || fail "the design's doe: $(wc -l < $D/doe.jsonl) rows, want 18"
expect_exit 0 env PARALLEL_SSH="ssh -F $D/ssh_config" timeout 120 sh $P -n 3 -S 3/127.0.0.1:$port --kinestat $KSABS \
  -v $V -o $D/rdoe.jsonl "doe $D/design.lua"
cmp -s $D/rdoe.jsonl $D/doe.jsonl || fail "3 shards of a doe over ssh (HOST:PORT) differ from the whole run: $(err | tail -3)"
[ -z "$(find $D/home -type f)" ] || fail "files left on the machine after the doe: $(find $D/home -type f)"
# a shard that fails there: kinestat cannot run on that machine; the run
# fails with its message, and writes no rows
printf '#!/bin/sh\ncase $PWD in "%s"/*) echo "kinestat: not on this machine" >&2; exit 3 ;; esac\nexec "%s" "$@"\n' \
  "$D/home" "$KSABS" > $D/brokenks
chmod +x $D/brokenks
expect_exit 1 timeout 120 sh $P -n 4 -S "2/$SSH" -S 2/: --kinestat $D/brokenks -v $V -o $D/failed.csv "$MC"
expect_err_match '^kinestat: not on this machine$'
expect_err_match '^kinestat-parallel: a shard failed \(its message is above\)$'
[ -e $D/failed.csv ] && fail "a run whose shard failed over ssh wrote $D/failed.csv"
# and a command that fails there: kinestat's message comes back over ssh
expect_exit 1 timeout 120 sh $P -n 2 -S "2/$SSH" --kinestat $KSABS -v $V -o $D/failed.csv 'mc 10 quantities=bogus'
expect_err_match "^kinestat: mc: unknown quantity 'bogus'"
[ -e $D/failed.csv ] && fail "a run whose command failed over ssh wrote $D/failed.csv"
[ -z "$(find $D/home -type f)" ] || fail "files left on the machine after the failed runs: $(find $D/home -type f)"
# the server stopped: no login any more (and sshd's pid file, which it
# removes when it ends, gone)
[ "$(cat $D/sshd.pid)" = "$sshd_pid" ] || fail "sshd's pid file: '$(cat $D/sshd.pid)', not $sshd_pid"
pid=$sshd_pid
stop_sshd
expect_exit 255 $SSH true
kill -0 $pid 2> /dev/null && fail "sshd (pid $pid) still runs"
[ -e $D/sshd.pid ] && fail "sshd's pid file is still there"
finish
