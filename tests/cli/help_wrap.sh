# help COMMAND in batch: a description longer than a line is wrapped
# within 80 columns (the table renderer wraps any text longer than a line,
# 80 characters), every word kept in order.
. tests/lib.sh
# (the description's lines: from "description" to "forms")
for c in travel corner opt sweep mc doe set import; do
  expect_exit 0 $KS -e "help $c"
  out | sed -n '/^description/,/^forms/p' | grep -v '^forms' | awk -v c="$c" 'length > 80 { bad = 1; print "help " c ", wide: " $0 } END { exit bad }' ||
    fail "help $c: its description is wider than 80 columns"
done
# the wrapped description reads as the table's, word for word
ks_lua <<'LUA' || fail "help travel's wrapped description is not the command's"
local p = assert(io.popen(os.getenv("KS") .. " -e 'help travel'"))
local text = p:read("a"); p:close()
local desc = assert(text:match("\ndescription%s+(.-)\n%S") or text:match("\ndescription%s+(.*)$"), "no description")
desc = desc:gsub("%s+", " "):gsub(" $", "")
local want = assert(kinestat.commands.travel, "no command travel in kinestat.commands").help
assert(desc == want, "the description reads:\n" .. desc .. "\nnot:\n" .. want)
LUA
# kinestat --help lists the commands as help does, row for row
expect_exit 0 "$KS" --help
out | sed -n '/^Commands/,$p' | tail -n +2 > /tmp/ks_help_list.$$
expect_exit 0 "$KS" -e help
out | tail -n +2 | cmp -s - /tmp/ks_help_list.$$ || fail "--help's list is not help's: $(out | tail -n +2 | diff - /tmp/ks_help_list.$$ | head -5)"
[ "$(wc -l < /tmp/ks_help_list.$$)" -ge 30 ] || fail "--help lists $(wc -l < /tmp/ks_help_list.$$) rows"
rm -f /tmp/ks_help_list.$$
finish
