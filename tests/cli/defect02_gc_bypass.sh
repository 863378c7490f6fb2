#!/bin/sh
# tests/cli/defect02_gc_bypass.sh - the __gc ban of vehicle files cannot be
# got round by a metatable whose own __index adds __gc while it is checked:
# setmetatable checks a raw copy by raw access, so no finalizer is ever set
# (one would loop at the end with hooks off).
cd "$(dirname "$0")/../.." || exit 1
. tests/lib.sh
scratch defect02
# the trap: reading mt.__gc (not raw) runs mt's metatable's __index, which
# puts a looping __gc into mt
cat > "$T/trap.lua" <<'EOS'
local mt = setmetatable({}, {__index = function(t, k)
  if k == "__gc" then t.__gc = function() while true do end end end
end})
local obj = setmetatable({}, mt)
mt = nil
obj = nil
EOS
sed -e 's/^return vehicle {/VEH = vehicle {/' "$V" >> "$T/trap.lua"
echo 'return VEH' >> "$T/trap.lua"
expect_exit 0 timeout 60 "$KS" -v "$T/trap.lua" --json -e 'show corners'
[ "$got" = 124 ] && fail "the finalizer ran for ever"
expect_out_match '"FL":\{[^}]*"K":22\.187'
# the metatable set is the copy: adding __gc to it afterwards sets no finalizer either
cat > "$T/late.lua" <<'EOS'
local obj = setmetatable({}, {})
getmetatable(obj).__gc = function() while true do end end
obj = nil
EOS
cat "$V" >> "$T/late.lua"
expect_exit 0 timeout 60 "$KS" -v "$T/late.lua" -e 'show vehicle'
[ "$got" = 124 ] && fail "a __gc added afterwards ran for ever"
# a plain __gc is still refused, by name
{ echo 'setmetatable({}, {__gc = function() end})'; cat "$V"; } > "$T/plain.lua"
expect_exit 1 timeout 60 "$KS" -v "$T/plain.lua" -e 'show vehicle'
expect_err_match "^kinestat: $T/plain.lua:1: '__gc' is not available in a vehicle file"
finish
