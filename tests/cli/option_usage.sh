# A bad option value is said with the form's usage, as a bad positional
# word is: "...; usage: travel AXLE_OR_CORNER FROM TO STEP [mode=bump|roll]".
. tests/lib.sh
expect_refused "^kinestat: travel: unknown mode 'foo' \(accepted: bump, roll\); usage: travel AXLE_OR_CORNER FROM TO STEP \[mode=bump\|roll\]$" \
  -e 'travel FL 0 10 5 mode=foo'
expect_refused "^kinestat: corner: unknown model 'x' \(accepted: paper, linkage\); usage: corner AY \[ax=AX\] \[model=paper\|linkage\] \[bias=P\] \[drive=rear\|front\|all\|SHARE\] \[brakes=outboard\|inboard\] \[gravity=off\|on\] \[check\] \[maxiter=N\] \[history\]$" \
  -e 'corner 3 model=x'
expect_refused "^kinestat: corner: maxiter must be a whole number from 1 to [0-9]+, not '0'; usage: corner AY " -e 'corner 3 maxiter=0'
# a keyword's value (size WxH) too
expect_refused "^kinestat: plot roll: size must be WIDTHxHEIGHT, .*; usage: plot roll \[to window\|terminal\|FILE\] \[size WxH\]$" \
  -e 'corner 3' -e 'plot roll size 3x3'
# the positional words as before
expect_refused "^kinestat: travel: STEP \(mm\) must be a finite number, not 'x'; usage: travel AXLE_OR_CORNER FROM TO STEP" \
  -e 'travel FL 0 10 x'
finish
