#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-signals.sh -- SIGINT and SIGTERM stop a long ensemble within a second, with no output file.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99

# stop_run SIGNAL WANT -- ARGS: start jamlab ARGS -o out.dat, send SIGNAL after
# half a second, expect exit status WANT within two seconds and no file.
stop_run() {
  sig=$1 want=$2; shift 3
  checks=$((checks + 1))
  "$JAMLAB" "$@" -o out.dat 2> err &
  pid=$!
  sleep 0.5
  t0=$(date +%s%N)
  kill "-$sig" "$pid"
  wait "$pid"
  got=$?
  t1=$(date +%s%N)
  ms=$(( (t1 - t0) / 1000000 ))
  [ "$got" -eq "$want" ] || fail "$sig to jamlab $1: exit $got, want $want"
  [ "$ms" -le 2000 ] || fail "$sig to jamlab $1: took $ms ms to stop"
  ls | grep -q '^out\.dat' && fail "$sig to jamlab $1: left an output file"
  grep -q "stopped by SIG$sig; no output written" err || fail "$sig to jamlab $1: no message"
}

stop_run INT 130 -- platoon --cars 1900 --replicas 64 --transient 100000 --steps 1000000
stop_run TERM 143 -- transient --length 20000 --density 0.1:0.9:0.1 --samples 100000
stop_run INT 130 -- open --variants --length 20000 --steps 200000 --samples 100

# A space-time diagram and the benchmark stop too, leaving no file (their
# outputs are opened before the work, as temporary files).
expect_stop spacetime 'out\.' 2000 -- spacetime --length 300 --steps 1000000000 \
  --dat out.dat --text out.txt
expect_stop bench 'out\.' 2000 -- bench --reps 20 -o out.dat
# The open road's diagram, and the platoon's trace and chaos modes, as well.
expect_stop "open diagram" 'out\.' 2000 -- open --length 2000 --steps 1000000000 --dat out.dat \
  --text out.txt
expect_stop "platoon --trace" 'out\.' 2000 -- platoon --cars 190 --length 7600 \
  --steps 1000000000 --trace out.dat
# (chaos keeps every row of every pair: 3e6 steps are 48 MB a pair, and
# still seconds of work)
expect_stop "platoon --chaos" 'out\.' 2000 -- platoon --cars 61 --length 1024 \
  --steps 3000000 --pairs 4 --chaos out.dat

# A figure stopped in one of its runs removes the files it had written.
checks=$((checks + 1))
"$JAMLAB" figure 12 --outdir sig 2> err &
pid=$!
sleep 0.5
kill -INT "$pid"
wait "$pid"
got=$?
[ "$got" -eq 130 ] || fail "INT to jamlab figure: exit $got, want 130"
[ -z "$(ls sig 2>/dev/null)" ] || fail "INT to jamlab figure: left $(ls sig)"
grep -q "stopped by SIGINT" err || fail "INT to jamlab figure: no message"
[ "$(wc -l < err)" -eq 1 ] || fail "INT to jamlab figure: not one line: $(cat err)"
finish
