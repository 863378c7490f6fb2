# plot destinations: a window where one can open, else the terminal (dumb
# sized to it, or sixel where asked), else a file by its extension.
# A stand-in gnuplot keeps the script it is sent, to see what was chosen
# (the real gnuplot-nox's fallback: tests/cli/plot_nox.sh).
. tests/lib.sh
D=build/tests/out/plot_dest.$$
mkdir -p $D/bin
cat > $D/bin/gnuplot <<EOF
#!/bin/sh
cat > $PWD/$D/script
echo "kinestat-terminal: \${FAKE_TERM:-qt}" >&2
[ -n "\$FAKE_OUT" ] && echo "\$FAKE_OUT"
exit 0
EOF
chmod +x $D/bin/gnuplot
fake() { PATH=$PWD/$D/bin:$PATH "$@"; }

# a display: the window terminals in gnuplot's order of preference, persist
fake env DISPLAY=:42 "$KSABS" -v $V -e 'plot geometry FL' > $D/out 2> $D/err || fail "window: $(cat $D/err)"
grep -q "set terminal qt persist size 800,600 noenhanced title 'kinestat: geometry'" $D/script || fail "no qt window in the script"
grep -q "set terminal wxt persist" $D/script && grep -q "set terminal x11 persist" $D/script || fail "no wxt/x11 fallbacks"
grep -Eq '^written to +window' $D/out && grep -Eq '^gnuplot terminal +qt' $D/out || fail "window record: $(head -3 $D/out)"
fake env WAYLAND_DISPLAY=wayland-0 DISPLAY= "$KSABS" -v $V -e 'plot geometry FL size 640x400' > $D/out 2>&1
grep -q "set terminal qt persist size 640,400" $D/script || fail "Wayland: no window of 640x400"
# no display: the text terminal, sized by COLUMNS and LINES when not a terminal
fake env -u DISPLAY -u WAYLAND_DISPLAY COLUMNS=100 LINES=40 TERM=xterm FAKE_TERM=dumb FAKE_OUT='a text chart' \
  "$KSABS" -v $V -e 'plot geometry' > $D/out 2> $D/err || fail "terminal: $(cat $D/err)"
grep -q 'set terminal dumb size 100,38 noenhanced' $D/script || fail "dumb not sized to COLUMNS x LINES-2: $(grep terminal $D/script)"
grep -q 'sixel' $D/script && fail "sixel asked for in an xterm"
grep -q '^a text chart' $D/out || fail "the terminal chart is not in the result"
# sixel where the terminal shows it (KINESTAT_SIXEL=1 or a known TERM), dumb if gnuplot lacks sixelgd
fake env -u DISPLAY KINESTAT_SIXEL=1 FAKE_TERM=sixelgd "$KSABS" -v $V -e 'plot geometry size 640x480' > $D/out 2>&1
grep -q "if (strstrt(GPVAL_TERMINALS, 'sixelgd') > 0)" $D/script && grep -q 'set terminal sixelgd size 640,480' $D/script \
  || fail "no sixel with KINESTAT_SIXEL=1"
fake env -u DISPLAY TERM=mlterm "$KSABS" -v $V -e 'plot geometry' > $D/out 2>&1
grep -q 'set terminal sixelgd' $D/script || fail "no sixel in mlterm"
# files by their extension, the size in pixels (PDF at 100 per inch)
fake "$KSABS" -v $V -e "plot geometry to $D/g.PDF size 1000x500" > $D/out 2>&1
grep -q 'set terminal pdfcairo size 10.00in,5.00in' $D/script || fail "PDF size in inches"
# gnuplot draws into the new file beside the chart's, its descriptor 3: no
# file name (a quote, a newline in it) ever reaches the script
grep -q "set output '/dev/fd/3'" $D/script || fail "PDF output"
fake "$KSABS" -v $V -e "plot geometry to $D/it's.png" > $D/out 2>&1
grep -q "set output '/dev/fd/3'" $D/script && ! grep -q "s\.png" $D/script \
  || fail "the file name reached gnuplot's script"
grep -q 'set terminal pngcairo size 800,600' $D/script && grep -q 'set terminal png size 800,600' $D/script \
  || fail "PNG: pngcairo, else png"
# a two-word option as one word: to=terminal, and Lua's { to = "terminal", size = "70x20" }
fake env -u DISPLAY -u WAYLAND_DISPLAY FAKE_TERM=dumb "$KSABS" -v $V -e 'plot travel FL -10 10 10 to=terminal size=70x20' \
  > $D/out 2> $D/err || fail "to=terminal: $(cat $D/err)"
grep -q 'set terminal dumb size 70,20' $D/script || fail "to=terminal size=70x20: not dumb at 70x20: $(grep terminal $D/script)"
fake env -u DISPLAY -u WAYLAND_DISPLAY FAKE_TERM=dumb "$KSABS" -v $V -s /dev/stdin > $D/out 2> $D/err <<'LUA' || fail "Lua { to = ... }: $(cat $D/err)"
local r = kinestat.plot("travel", "FL", -10, 10, 10, { to = "terminal", size = "70x20" })
assert(r.size[1] == 70 and r.size[2] == 20, "the chart's size")
LUA
rm -rf $D
finish
