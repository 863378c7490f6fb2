# tests/check.h, the unit tests' harness: a failed CHECK fails the program
# (exit status 1, check_report's count), inside a TEST or outside any TEST;
# a program whose checks all pass exits 0; tests/run counts the failure.
. tests/lib.sh
need cc
T=$(mktemp -d /tmp/ks_check.XXXXXX)
trap 'rm -rf "$T"' EXIT
# prog NAME BODY: a unit test program of BODY, built against tests/check.h
prog() {
  printf '#include "check.h"\nint main(void)\n{\n%s\n\treturn check_report();\n}\n' "$2" > "$T/$1.c"
  cc -std=c11 -Wall -Wextra -Werror -Itests -o "$T/$1" "$T/$1.c" -lm 2> "$T/$1.err" || fail "$1 does not build: $(cat "$T/$1.err")"
}
# runs NAME STATUS REGEX...: the program exits STATUS and prints lines matching each REGEX
runs() {
  name=$1; want=$2; shift 2
  "$T/$name" > "$T/$name.out" 2>&1
  got=$?
  [ "$got" = "$want" ] || fail "$name: exit $got, want $want: $(cat "$T/$name.out")"
  for re; do grep -Eq -- "$re" "$T/$name.out" || fail "$name: no line /$re/ in: $(cat "$T/$name.out")"; done
}
prog stray '	CHECK(1 + 1 == 3);
	TEST("a passing test") { CHECK(1); }'
runs stray 1 '^FAIL a check outside any TEST$' 'stray\.c:[0-9]+: CHECK\(1 \+ 1 == 3\) failed$' \
  '^1 failed checks outside any TEST$' '^1 passed, 1 failed$'
prog stray_near '	CHECK_NEAR(22.187, 22.0, 1e-3);
	TEST("a passing test") { CHECK_NEAR(1.0, 1.0, 0); }'
runs stray_near 1 '^FAIL a check outside any TEST$' 'want 22 \+- 0\.001$' '^1 passed, 1 failed$'
prog inside '	TEST("a failing test") { CHECK_NEAR(3.053, 3.0, 0.01); }
	TEST("a passing test") { CHECK(1); }'
runs inside 1 '^FAIL a failing test$' '^ok   a passing test$' '^1 passed, 1 failed$'
prog pass '	CHECK(2 > 1);
	TEST("a passing test") { CHECK_NEAR(3.053, 3.05, 0.01); }'
runs pass 0 '^ok   a passing test$' '^1 passed, 0 failed$'
grep -q 'FAIL' "$T/pass.out" && fail "pass: a FAIL line: $(cat "$T/pass.out")"
# the runner counts the stray failure of a unit program
mkdir -p "$T/tree/tests"
cp tests/run "$T/tree/tests/run"
mkdir -p "$T/tree/build/tests"; cp "$T/stray" "$T/tree/build/tests/unit_stray"
sh "$T/tree/tests/run" > "$T/run.out" 2>&1
rc=$?
[ $rc = 1 ] || fail "tests/run with a stray failed check: exit $rc, want 1"
grep -q '^FAIL build/tests/unit_stray$' "$T/run.out" || fail "tests/run does not report the unit program: $(cat "$T/run.out")"
[ "$(tail -n 1 "$T/run.out")" = "1 passed, 1 failed, 0 skipped" ] || fail "tests/run's last line: $(tail -n 1 "$T/run.out")"
finish
