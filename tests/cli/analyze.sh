# analyze: the paper's numerical example as a table and as JSON (paper example)
. tests/lib.sh
expect_exit 0 $KS -v $V -e 'analyze 3.0' --json
out > build/tests/out/analyze.json
ks_lua <<'LUA' || fail "analyze JSON does not hold the paper example's figures"
local json = dofile("tests/json.lua")
local f = assert(io.open("build/tests/out/analyze.json")); local lines = {}
for l in f:lines() do lines[#lines + 1] = l end
assert(#lines == 1, "one JSON document on one line, got " .. #lines)
local r = json.decode(lines[1])
local function near(a, b, t, what) assert(math.abs(a - b) <= t, string.format("%s = %.6g, want %.6g", what, a, b)) end
for _, c in ipairs({ "FL", "FR", "RL", "RR" }) do
  local k = r.corners[c]
  assert(k.rank == 5, c .. " rank")
  assert(#k.SH == 6 and #k.rs == 6 and #k.rH == 6, c .. " screws")
end
near(r.corners.FL.K, 22.187, 5e-4, "FL K"); near(r.corners.RR.K, 21.210, 5e-4, "RR K")
near(r.corners.FL.motion_ratio, 0.8600, 5e-5, "FL ratio")
near(r.n[1], -0.987, 5e-4, "n1"); near(r.n[2], 0.987, 5e-4, "n2"); near(r.n[3], 1, 5e-4, "n3")
assert(#r.Jp == 3 and #r.Jp[1] == 6 and #r.Jrp == 3 and #r.stiffness == 3 and #r.stiffness[1] == 3, "matrix shapes")
near(r.Jrp[2][3], 764.96, 5e-3, "Jrp R_H2 heave")
near(r.stiffness[1][1], 42.85, 5e-3, "K11"); near(r.stiffness[3][3], 42.42, 5e-3, "K33")
near(r.lambda[1], 1753.25, 5e-3, "lambda1"); near(r.lambda[2], -1753.25, 5e-3, "lambda2")
near(r.dl[1], 40.92, 5e-3, "dl1"); near(r.dl[3], 40.38, 5e-3, "dl3")
near(r.Dr[4], 0.0531, 5e-5, "Dr roll")
near(r.roll_axis.direction[1], 1, 1e-9, "roll axis"); near(r.roll_axis.pitch, 0, 1e-6, "roll axis pitch")
LUA
# the table shows the same with units
expect_exit 0 $KS -v $V -e 'analyze 3'
expect_out_match 'K  wheel rate, eq. 25 \(N/mm\) +22\.1871 +22\.1871 +21\.2105 +21\.2105$'
expect_out_match 'lambda.* 1753\.2468 +-1753\.2468'
expect_out_match 'roll q4 +3\.0445 +deg'
# default AY is 0: no displacement
expect_exit 0 $KS -v $V -e analyze --json
grep -q '"Dr":\[0,0,0,0,0,0\]' /tmp/ks_out.$$ || fail "analyze without AY is not at rest"
# several -e on the same live model, one JSON line each, also for changes
expect_exit 0 $KS -v $V --json -e 'spring RR off' -e 'analyze 3' -e 'spring RR on'
[ "$(out | wc -l)" = 3 ] || fail "three commands gave $(out | wc -l) JSON lines"
out | sed -n 2p | grep -q '"RR":{[^}]*"K":0[,}]' || fail "spring RR off did not reach analyze"
# usage errors
expect_exit 1 $KS -v $V -e 'analyze x'
expect_err_match "analyze: AY \(m/s\^2\) must be a finite number, not 'x'"
expect_exit 1 $KS -e 'analyze 3'
expect_err_match 'no vehicle loaded'
expect_exit 0 $KS --version
expect_out_match '^kinestat [0-9]'
expect_exit 0 $KS --help
expect_out_match 'usage: kinestat'
# -e takes Lua lines as the workbench does, and says when a word is neither
expect_exit 0 $KS -v $V -e 'x = kinestat.analyze(3).corners.FL.K' -e 'print(string.format("%.3f", x))'
[ "$(out)" = "22.187" ] || fail "-e Lua: $(out)"
expect_exit 1 $KS -v $V -e 'analzse 3'
expect_err_match "unknown command 'analzse'; did you mean 'analyze'\?"
expect_exit 1 $KS -v $V -e 'for i = 1, 2 do'
expect_err_match 'the Lua chunk is not complete'
finish
