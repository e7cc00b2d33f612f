#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-spacetime.sh -- the text diagram, the .dat file, the gnuplot script, reproducibility.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99

# Fig. 1 as in the paper: parallel, rho = 0.27, vmax = L = 70, a disturbance.
expect_status 0 "fig 1 run" -- spacetime --update parallel --length 70 \
  --density 0.27 --vmax inf --disturb --seed 1 --dat f1.dat --gnuplot f1.gp \
  --text f1.txt
[ -s out ] && fail "--text still wrote the diagram to stdout"
lines=$(grep -vc '^#' f1.txt)
bad=$(grep -v '^#' f1.txt | grep -cvE '^[.0-9*]{70}$')
[ "$bad" -eq 0 ] || fail "$bad diagram lines are not 70 cells of [.0-9*]"
grep -q '^# steady state: tau_t = [0-9]' f1.txt || fail "no steady-state marker"
grep -q '^# disturbance: car [0-9]* slowed by 1' f1.txt || fail "no disturbance marker"
grep -q '^# steady state: tau_d = [0-9]' f1.txt || fail "no damage-time marker"
# five lines between the steady state and the disturbance, as in Fig. 1
n=$(awk '/tau_t/ {on = 1; next} /disturbance in the next/ {print k; exit} on && !/^#/ {k++}' f1.txt)
[ "$n" = 5 ] || fail "$n lines between steady state and disturbance, want 5"
# .dat header contract and size: 19 cars per line
for h in '^# jamlab [0-9]' '^# command: jamlab spacetime ' '^# seed: 1$' \
         '^# param length = 70$' '^# param cars = 19$' '^# param vmax = inf$' \
         '^# columns: t car x v$'; do
  grep -q "$h" f1.dat || fail "f1.dat header lacks $h"
done
rows=$(grep -vc '^#' f1.dat)
[ "$rows" -eq $((lines * 19)) ] || fail "f1.dat has $rows rows, want $((lines * 19))"
# the diagram redrawn from the .dat (x, v per step) equals the text lines
awk '!/^#/ { if ($1 != t) { if (t) print s; t = $1; s = sprintf("%70s", ""); gsub(/ /, ".", s) }
             c = ($4 > 9) ? "*" : $4; s = substr(s, 1, $3) c substr(s, $3 + 2) }
     END { print s }' f1.dat > redrawn.txt
grep -v '^#' f1.txt | cmp -s - redrawn.txt || fail "the .dat does not match the diagram"
# the parallel steady state has mean speed (L-N)/N: speeds add up to 51
last=$(grep -v '^#' f1.txt | tail -n 1)
sum=$(printf '%s\n' "$last" | awk '{ s = 0; for (i = 1; i <= length($0); i++) { c = substr($0, i, 1); if (c != ".") s += c } print s }')
[ "$sum" -eq 51 ] || fail "last line's speeds add up to $sum, want L-N = 51"

# The same command and seed give the same bytes; another seed does not.
"$JAMLAB" spacetime --disturb --seed 5 > a.txt
"$JAMLAB" spacetime --disturb --seed 5 > b.txt
"$JAMLAB" spacetime --disturb --seed 6 > c.txt
cmp -s a.txt b.txt || fail "same seed, different output"
cmp -s a.txt c.txt && fail "different seeds, same output"
checks=$((checks + 2))

# Fig. 2: left circular ends in one cluster of 21 cars at speed L-N = 49.
expect_status 0 "fig 2 run" -- spacetime --update left --density 0.3 \
  --until-steady --after 2
tail -n 1 out | grep -q '^[.*]*$' || fail "left circular last line has slow cars"
[ "$(tail -n 1 out | tr -cd '*' | wc -c)" -eq 21 ] || fail "left: not 21 fast cars"
# Right circular ends in a cycle of period N-1 = 20.
expect_status 0 "right circular" -- spacetime --update right --density 0.3 --until-steady
grep -q '^# cycle of period 20 ' out || fail "right circular: no period-20 cycle"
# Left circular disturbance (a car loses 2 right after moving): every .dat
# row carries the speed the car moved with, so x(t+1) = x(t) + v(t) mod L
# for every car and step, the disturbed step too (it showed the lowered
# speed once: car 2 moved 49 cells in step 54 but its row said 47).
expect_status 0 "left disturbed" -- spacetime --update left --density 0.3 \
  --disturb --seed 1 --dat l.dat
grep -q '^# disturbance: car 2 slowed by 2 after moving (step 54): it moved with v = 49' out ||
  fail "left: no disturbance line with the speed moved with"
bad=$(awk -v L=70 '!/^#/ { x[$1, $2] = $3; v[$1, $2] = $4; if ($1 > T) T = $1; if ($2 > C) C = $2 }
  END { n = 0; for (t = 1; t < T; t++) for (c = 0; c <= C; c++)
          if ((x[t + 1, c] - x[t, c] + L) % L != v[t, c]) n++; print n }' l.dat)
[ "$bad" = 0 ] || fail "left disturbed: $bad .dat rows whose v is not the cells moved"
# vmax = 5: the diagram line of the disturbed step (the one above its '#'
# line) shows every car at 5, the speed it moved with, not the 3 it carries on
expect_status 0 "left vmax 5 disturbed" -- spacetime --update left --vmax 5 --density 0.3 \
  --disturb --seed 1
awk '/^# disturbance: car/ { print prev; exit } !/^#/ { prev = $0 }' out | grep -qE '^[.5]+$' ||
  fail "left vmax 5: the disturbed step's line does not show the speeds moved with"
# A run that ends in a cycle (right circular) is not disturbed, and says so.
expect_status 0 "right cycle --disturb" -- spacetime --update right --density 0.3 --disturb \
  --dat r.dat
grep -q '^# no disturbance: the run ended in a cycle of period 20' out ||
  fail "right --disturb: no '# no disturbance' line"
grep -q '^# event after step [0-9]*: no disturbance: the run ended in a cycle' r.dat ||
  fail "right --disturb: the .dat does not say it was not disturbed"
grep -q 'note: not disturbed: the run ended in a cycle of period 20' err ||
  fail "right --disturb: no note on stderr"
grep -q 'slowed by' out && fail "right --disturb: a cycle was disturbed"
checks=$((checks + 2))
# A step cap that is too small is reported as censored.
expect_status 0 "censored" -- spacetime --until-steady --max-steps 2
grep -q 'censored' out || fail "no censored marker"
# Fixed number of steps, vmax 5 (Fig. 5): 30 lines, speeds at most 5.
expect_status 0 "fig 5 run" -- spacetime --vmax 5 --density 0.1 --steps 30
[ "$(grep -vc '^#' out)" -eq 30 ] || fail "--steps 30 did not draw 30 lines"
grep -v '^#' out | grep -q '[6-9*]' && fail "vmax 5 diagram shows speeds above 5"

# Failing writes: exit 1, a message, no file left behind.
if [ -w /dev/full ]; then
  expect_status 1 "dat to /dev/full" -- spacetime --dat /dev/full
  grep -q "cannot write '/dev/full'" err || fail "/dev/full: no message"
  checks=$((checks + 1))
  "$JAMLAB" spacetime > /dev/full 2> err
  [ $? -eq 1 ] || fail "stdout on /dev/full does not exit 1"
fi
expect_status 1 "missing directory" -- spacetime --dat nodir/x.dat
[ -e nodir ] && fail "missing directory was created"
ls | grep -q 'tmp' && fail "a temporary file was left behind"

# The gnuplot script draws the .dat (when gnuplot is installed).
if command -v gnuplot >/dev/null 2>&1; then
  checks=$((checks + 1))
  gnuplot f1.gp 2> gp.err || fail "gnuplot f1.gp failed: $(cat gp.err)"
  [ -s f1.png ] && [ -s f1.pdf ] || fail "gnuplot f1.gp made no png/pdf"
fi
finish
