#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-writes.sh -- every output of every command: a failed write exits 1 with a message and leaves no file.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99
mkdir out
"$JAMLAB" transient --length 30,60 --density 0.3 --samples 2 > t.dat

# Each case: the command (small) and the option that names its output file.
while IFS='|' read -r what opt args; do
  [ -n "$what" ] || continue
  for target in nodir/x.dat /dev/full; do
    [ "$target" = /dev/full ] && [ ! -w /dev/full ] && continue
    checks=$((checks + 1))
    # shellcheck disable=SC2086
    (cd out && "$JAMLAB" $args "$opt" "$target" > ../stdout 2> ../err)
    got=$?
    [ "$got" -eq 1 ] || fail "$what to $target: exit $got, want 1"
    grep -q "^jamlab [a-z]*: cannot write '$target'" err || fail "$what to $target: no message ($(cat err))"
    [ -z "$(ls out)" ] || fail "$what to $target: left $(ls out)"
  done
done <<'EOF_CASES'
spacetime text|--text|spacetime --steps 5
spacetime dat|--dat|spacetime --steps 5
spacetime gnuplot|--gnuplot|spacetime --steps 5 --dat ../s.dat
transient|-o|transient --length 30 --density 0.3 --samples 2
flow|-o|flow --length 30 --density 0.3 --samples 2
open table|-o|open --length 30 --steps 20 --text ../o.txt
open diagram|--text|open --length 30 --steps 20
open headways|--headways|open --length 30 --steps 20 --text ../o.txt
open variants|-o|open --variants --length 30 --steps 40 --samples 1
platoon|-o|platoon --cars 10 --transient 10 --steps 100 --replicas 1 --boot 2
platoon trace|--trace|platoon --cars 10 --steps 10
platoon chaos|--chaos|platoon --cars 10 --steps 10
platoon closed|--closed|platoon --cars 10 --steps 10
fit|-o|fit --x L --y tau_t ../t.dat
bench|-o|bench --reps 1 --seconds 0.01
EOF_CASES
finish
