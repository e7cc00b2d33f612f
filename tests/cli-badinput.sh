#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-badinput.sh -- bad input exits 2 with a one-line reason and writes no file.
. "${srcdir:-.}/tests/cli-lib.sh"

# Each case: a description, then the arguments (one string, split on blanks).
while IFS='|' read -r what args; do
  [ -n "$what" ] || continue
  checks=$((checks + 1))
  extra="--text bad.txt --dat bad.dat"
  case $args in
  *--gnuplot*) extra="--text bad.txt" ;;
  platoon* | fit*) extra="-o bad.dat" ;; # (their one table)
  esac
  # shellcheck disable=SC2086
  (cd "$tmp" && "$JAMLAB" $args $extra >out 2>err </dev/null)
  got=$?
  [ "$got" -eq 2 ] || fail "$what: exit $got, want 2 (jamlab $args)"
  [ "$(wc -l <"$tmp/err")" -eq 1 ] || fail "$what: stderr is not one line"
  grep -q '^jamlab' "$tmp/err" || fail "$what: message does not start with jamlab"
  [ -s "$tmp/out" ] && fail "$what: wrote to stdout"
  ls "$tmp" | grep -q 'bad\.' && fail "$what: an output file was created"
  rm -f "$tmp"/bad.*
done <<'EOF_CASES'
more cars than cells|spacetime --length 10 --cars 11
no cars|spacetime --length 10 --cars 0
negative cars|spacetime --cars -3
density zero|spacetime --density 0
density above one|spacetime --density 1.5
density negative|spacetime --density -0.2
density not a number|spacetime --density abc
density nan|spacetime --density nan
density rounds to no car|spacetime --length 10 --density 0.01
vmax zero|spacetime --vmax 0
vmax negative|spacetime --vmax -5
vmax not a number|spacetime --vmax fast
vmax trailing garbage|spacetime --vmax 5x
unknown scheme|spacetime --update diagonal
length trailing garbage|spacetime --length 10x
length zero|spacetime --length 0
length overflow|spacetime --length 99999999999999999999
steps zero|spacetime --steps 0
steps trailing garbage|spacetime --steps 3.5
seed negative|spacetime --seed -1
seed not a number|spacetime --seed x
cars and density|spacetime --cars 5 --density 0.2
steps with until-steady|spacetime --until-steady --steps 5
after without until-steady|spacetime --after 3
max-steps without until-steady|spacetime --max-steps 3
gnuplot without dat|spacetime --gnuplot bad.gp
unknown option|spacetime --frobnicate
missing value|spacetime --length
stray argument|spacetime extra
init-speed unknown|spacetime --init-speed fast
open vmax inf|open --vmax inf
open vmax above its limit|open --vmax 2000000
open vmax trailing garbage|open --vmax 5x
open unknown injection|open --inject sideways
open unknown start|open --init full
open table in the file of the space-time rows|open -o bad.dat
open stray argument|open extra
platoon vmax inf|platoon --vmax inf
platoon vmax trailing garbage|platoon --vmax 5x
platoon unknown precision|platoon --precision half
platoon trace beside the table|platoon --trace bad.trace
fit two input files|fit --x a --y b one.dat two.dat
fit without --y|fit --x a -
fit where without =|fit --x a --y b --where L -
EOF_CASES
finish
