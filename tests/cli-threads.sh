#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-threads.sh -- when the system refuses threads (ulimit -u for an unprivileged user), every parallel command says so in jamlab's one line, exit 1, and leaves no file.
. "${srcdir:-.}/tests/cli-lib.sh"
# a build without OpenMP starts no threads (make check runs in the build tree)
if grep -q '^OPENMP_CFLAGS = *$' Makefile 2> /dev/null; then echo "built without OpenMP: skipped"; exit 77; fi
cd "$tmp" || exit 99
# root can drop to nobody and set a process limit that root itself would not obey
[ "$(id -u)" -eq 0 ] || { echo "not root: skipped"; exit 77; }
command -v setpriv > /dev/null && command -v bash > /dev/null || { echo "no setpriv or bash: skipped"; exit 77; }
chmod 755 "$tmp"
cp "$JAMLAB" "$tmp/jl" && chmod 755 "$tmp/jl"
mkdir out && chmod 777 out
awk 'BEGIN { for (i = 1; i <= 300; i++) print int(1 + 1000 / i) }' > out/s.txt
limited() { setpriv --reuid=65534 --regid=65534 --clear-groups bash -c "ulimit -u 1; exec $tmp/jl $*"; }
# a program that cannot start even alone under the limit (a sanitizer's runtime) cannot be tested
limited --version > /dev/null 2>&1 || { echo "the program does not start under ulimit -u 1: skipped"; exit 77; }
while IFS='|' read -r cmd args; do
  [ -n "$cmd" ] || continue
  checks=$((checks + 1))
  limited "$cmd $args" > stdout 2> err
  got=$?
  [ "$got" -eq 1 ] || fail "$cmd under ulimit -u 1: exit $got, want 1 ($(head -c 200 err))"
  grep -q "^jamlab $cmd: .*cannot create the threads (a system limit on processes or threads)" err ||
    fail "$cmd under ulimit -u 1: message '$(head -c 200 err)'"
  [ "$(wc -l < err)" -eq 1 ] || fail "$cmd under ulimit -u 1: not one line: $(head -c 300 err)"
  ls out | grep -q '^o\.' && fail "$cmd under ulimit -u 1: left $(ls out | grep '^o\.')"
  # the same command without the limit runs
  setpriv --reuid=65534 --regid=65534 --clear-groups "$tmp/jl" $cmd $args > /dev/null 2>&1 ||
    fail "$cmd without the limit: exit $?"
  rm -f out/o.*
done <<EOF_CASES
transient|--length 100 --density 0.1 --samples 20 -j 2 -o $tmp/out/o.dat
platoon|--cars 20 --steps 1000 --replicas 4 -j 2 -o $tmp/out/o.dat
platoon|--cars 61 --length 1024 --steps 500 --pairs 4 -j 2 --chaos $tmp/out/o.dat
open|--variants --length 100 --steps 300 --samples 2 -j 2 -o $tmp/out/o.dat
fit|--mle --boot 5 --gof 5 -j 2 -o $tmp/out/o.dat $tmp/out/s.txt
bench|--reps 1 --seconds 0.005 -j 2 -o $tmp/out/o.dat
EOF_CASES
finish
