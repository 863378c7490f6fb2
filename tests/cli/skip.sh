# The one skip policy (need in tests/lib.sh): a test whose tool is missing is
# skipped, never passed.  Every test that needs a tool says so with `need`
# (none looks for a tool on its own, none runs a Lua of its own), and on a
# PATH without those tools each exits 77 saying what is missing; tests/run
# counts 77 as skipped ("N passed, M failed, K skipped"), for scripts and
# unit programs alike, and fails only when something failed (a test named
# that is not there has failed).  (scripts/install-deps installs every tool,
# so in CI they all run.)
. tests/lib.sh
T=$(mktemp -d /tmp/ks_skip.XXXXXX)
trap 'rm -rf "$T"' EXIT
needers=$(grep -l '^need ' tests/cli/*.sh tests/pty/*.sh)
for t in tests/cli/plot.sh tests/cli/plot_man.sh tests/cli/plot_nox.sh tests/cli/man_render.sh \
         tests/cli/sweep_progress.sh tests/cli/check_harness.sh tests/pty/workbench.sh; do
  echo "$needers" | grep -qx "$t" || fail "$t does not say with need what it needs"
done
grep -n 'command -v' tests/cli/*.sh tests/pty/*.sh tests/lua/*.lua | grep -v '^tests/cli/skip\.sh:' > "$T/own" &&
  fail "tests that look for a tool on their own instead of need: $(cat "$T/own")"
# no test runs a Lua interpreter of its own: its Lua runs in kinestat -s (ks_lua)
grep -En '(^|[|;&(]) *([A-Za-z_]+=[^ ]* )*(env [^ ]+ )?lua(5\.[0-9])? ' tests/cli/*.sh tests/pty/*.sh > "$T/lua" &&
  fail "tests that run lua instead of ks_lua: $(cat "$T/lua")"
# a PATH of every command but the tools the tests need
mkdir "$T/bin"
ln -s /usr/local/bin/* /usr/bin/* /bin/* "$T/bin/" 2>/dev/null
for tool in $(sed -n 's/^need //p' $needers); do rm -f "$T/bin/$tool"; done
[ -e "$T/bin/gnuplot" ] || [ -e "$T/bin/tmux" ] && fail "gnuplot or tmux is still on the test's PATH"
for t in $needers; do
  PATH="$T/bin" /bin/sh "$t" > "$T/out" 2>&1 < /dev/null
  rc=$?
  [ $rc = 77 ] || fail "$t without its tool: exit $rc, want 77 (skipped): $(head -c 300 "$T/out")"
  grep -Eq '^skipped: [a-z0-9+.-]+ is not installed$' "$T/out" || fail "$t does not say what is missing: $(head -c 300 "$T/out")"
done
# the runner, on a tree of four tests: one passes, a script and a unit
# program are skipped, one fails
mkdir -p "$T/tree/tests/cli"
cp tests/run "$T/tree/tests/run"
echo 'exit 0' > "$T/tree/tests/cli/a_pass.sh"
printf 'echo "skipped: frob is not installed"\nexit 77\n' > "$T/tree/tests/cli/b_skip.sh"
printf 'echo "     FAIL: it broke"\nexit 1\n' > "$T/tree/tests/cli/c_fail.sh"
mkdir -p "$T/tree/build/tests"
printf '#!/bin/sh\necho "skipped: frob is not installed"\nexit 77\n' > "$T/tree/build/tests/unit_skip"
chmod +x "$T/tree/build/tests/unit_skip"
sh "$T/tree/tests/run" > "$T/out" 2>&1
rc=$?
[ $rc = 1 ] || fail "runner with a failure: exit $rc, want 1"
[ "$(tail -n 1 "$T/out")" = "1 passed, 1 failed, 2 skipped" ] || fail "runner's last line: $(tail -n 1 "$T/out")"
grep -q '^skip tests/cli/b_skip.sh: skipped: frob is not installed$' "$T/out" || fail "the skip is not reported: $(cat "$T/out")"
grep -q '^skip build/tests/unit_skip: skipped: frob is not installed$' "$T/out" || fail "the unit program's skip is not reported: $(cat "$T/out")"
grep -q '^FAIL tests/cli/c_fail.sh' "$T/out" || fail "the failure is not reported: $(cat "$T/out")"
rm "$T/tree/tests/cli/c_fail.sh"
sh "$T/tree/tests/run" > "$T/out" 2>&1
rc=$?
[ $rc = 0 ] || fail "runner with a pass and skips: exit $rc, want 0"
[ "$(tail -n 1 "$T/out")" = "1 passed, 0 failed, 2 skipped" ] || fail "runner's last line: $(tail -n 1 "$T/out")"
# a test named that is not there fails
sh "$T/tree/tests/run" tests/cli/a_pass.sh tests/cli/gone.sh > "$T/out" 2>&1
rc=$?
[ $rc = 1 ] && grep -q '^FAIL tests/cli/gone.sh: no such test$' "$T/out" || fail "runner with a missing test: exit $rc: $(cat "$T/out")"
finish
