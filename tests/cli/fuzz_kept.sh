#!/bin/sh
# tests/cli/fuzz_kept.sh - the inputs a fuzz target once failed on
# (tests/fuzz/crashes/TARGET, kept by make fuzz), through kinestat itself,
# so that they run in the sanitizer pass too, without clang: a vehicle
# input loads or is refused with exit status 1 and a message that names the
# file; a command-line input runs line by line as -e commands (every '/' a
# '_', in a scratch folder, as the target runs it), exit status 0 or 1.
# And what they found, by name: a compiled Lua chunk (the first was "\033#")
# is refused naming the file, not with Lua's "attempt to load a binary
# chunk" alone.
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch fuzz_kept
need luac5.4
n=0
for f in tests/fuzz/crashes/vehicle/*; do
  [ -f "$f" ] || continue
  n=$((n + 1))
  cp "$f" "$T/kept.lua"
  "$KS" -v "$T/kept.lua" -e 'show vehicle' > "$T/out" 2> "$T/err"; rc=$?
  case $rc in
    0) ;;
    1) grep -q "^kinestat: .*$T/kept.lua" "$T/err" || fail "$f: the refusal does not name the file: $(head -c 300 "$T/err")";;
    *) fail "$f: exit status $rc: $(head -c 300 "$T/err")";;
  esac
done
[ "$n" -ge 1 ] || fail "no kept vehicle inputs in tests/fuzz/crashes/vehicle"
for f in tests/fuzz/crashes/cmdline/*; do
  [ -f "$f" ] || continue
  set --
  while IFS= read -r line || [ -n "$line" ]; do
    [ $# -lt 16 ] && set -- "$@" -e "$(printf '%s' "$line" | tr '/' '_' | tr -d '\000')"
  done < "$f"
  [ $# -gt 0 ] || continue
  (cd "$T" && "$KSABS" -v "$VABS" "$@" > out 2> err); rc=$?
  [ "$rc" -le 1 ] || fail "$f: exit status $rc: $(head -c 300 "$T/err")"
done
# what the first one found
printf '\033#' > "$T/esc.lua"
expect_exit 1 "$KS" -v "$T/esc.lua" -e 'show vehicle'
expect_err_match "^kinestat: $T/esc\.lua: a compiled Lua chunk \(the output of luac\), not the text of a vehicle file$"
luac5.4 -o "$T/paper.luac" "$V"
expect_exit 1 "$KS" -v "$T/paper.luac" -e 'show vehicle'
expect_err_match "^kinestat: $T/paper\.luac: a compiled Lua chunk \(the output of luac\), not the text of a vehicle file$"
finish
