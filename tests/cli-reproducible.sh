#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-reproducible.sh -- every command that draws random numbers: the same bytes for any thread count, other bytes for another seed.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99

# same_bytes NAME SEEDED ARGS...: OMP_NUM_THREADS 1, 2, 3, 8 and --threads 2
# give one table (--threads changes only the recorded command line); with
# SEEDED = yes, --seed 99 gives another (the steady flows are exact laws,
# the same for every start: there it must not).
same_bytes() {
  name=$1 seeded=$2; shift 2
  for n in 1 2 3 8; do
    OMP_NUM_THREADS=$n "$JAMLAB" "$@" > "$name.$n" 2>/dev/null || fail "$name: run on $n threads failed"
  done
  "$JAMLAB" "$@" --threads 2 > "$name.j" 2>/dev/null || fail "$name: --threads 2 failed"
  "$JAMLAB" "$@" --seed 99 > "$name.s" 2>/dev/null || fail "$name: --seed 99 failed"
  for n in 2 3 8; do
    checks=$((checks + 1))
    cmp -s "$name.1" "$name.$n" || fail "$name: $n threads differ from 1"
  done
  checks=$((checks + 2))
  grep -v '^# command:' "$name.1" > a; grep -v '^# command:' "$name.j" > b
  cmp -s a b || fail "$name: --threads 2 differs from 1 thread"
  grep -v '^#' "$name.1" > a; grep -v '^#' "$name.s" > b
  if [ "$seeded" = yes ]; then
    cmp -s a b && fail "$name: another seed gives the same table"
  else
    cmp -s a b || fail "$name: the exact flows depend on the seed"
  fi
}

same_bytes transient yes transient --length 50,100 --density 0.1:0.5:0.2 --samples 30 --seed 5
same_bytes flow no flow --vmax inf --update left --length 60 --density 0.2,0.6 --samples 10 --seed 5
same_bytes variants yes open --variants --length 80 --steps 400 --samples 3 --seed 5
same_bytes platoon yes platoon --cars 30 --transient 500 --steps 5000 --replicas 4 --perturb 0.01 --boot 10 --seed 5
finish
