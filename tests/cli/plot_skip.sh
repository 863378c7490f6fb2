# A test whose tool is missing is skipped, not passed: plot.sh and
# plot_man.sh without gnuplot and sweep_progress.sh without tmux exit 77,
# and tests/run counts 77 as skipped ("N passed, M failed, K skipped"),
# failing only when something failed.  (scripts/install-deps installs
# gnuplot and tmux, so in CI they run.)
. tests/lib.sh
T=$(mktemp -d /tmp/ks_skip.XXXXXX)
trap 'rm -rf "$T"' EXIT
# a PATH with what the scripts need before they look for their tool, and no gnuplot or tmux
mkdir "$T/bin"
for c in mkdir cat rm; do ln -s "$(command -v $c)" "$T/bin/$c"; done
for t in plot plot_man sweep_progress; do
  PATH="$T/bin" /bin/sh tests/cli/$t.sh > "$T/out" 2>&1
  rc=$?
  [ $rc = 77 ] || fail "tests/cli/$t.sh without its tool: exit $rc, want 77 (skipped): $(cat "$T/out")"
  grep -q 'is not installed' "$T/out" || fail "tests/cli/$t.sh does not say what is missing: $(cat "$T/out")"
done
# the runner, on a tree of three tests: one passes, one is skipped, one fails
mkdir -p "$T/tree/tests/cli"
cp tests/run "$T/tree/tests/run"
echo 'exit 0' > "$T/tree/tests/cli/a_pass.sh"
printf 'echo "frob is not installed: skipped"\nexit 77\n' > "$T/tree/tests/cli/b_skip.sh"
printf 'echo "     FAIL: it broke"\nexit 1\n' > "$T/tree/tests/cli/c_fail.sh"
sh "$T/tree/tests/run" > "$T/out" 2>&1
rc=$?
[ $rc = 1 ] || fail "runner with a failure: exit $rc, want 1"
[ "$(tail -n 1 "$T/out")" = "1 passed, 1 failed, 1 skipped" ] || fail "runner's last line: $(tail -n 1 "$T/out")"
grep -q '^skip tests/cli/b_skip.sh: frob is not installed: skipped$' "$T/out" || fail "the skip is not reported: $(cat "$T/out")"
grep -q '^FAIL tests/cli/c_fail.sh' "$T/out" || fail "the failure is not reported: $(cat "$T/out")"
rm "$T/tree/tests/cli/c_fail.sh"
sh "$T/tree/tests/run" > "$T/out" 2>&1
rc=$?
[ $rc = 0 ] || fail "runner with a pass and a skip: exit $rc, want 0"
[ "$(tail -n 1 "$T/out")" = "1 passed, 0 failed, 1 skipped" ] || fail "runner's last line: $(tail -n 1 "$T/out")"
finish
