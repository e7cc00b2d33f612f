#!/bin/sh
# cli-platoon.sh -- jamlab platoon: the histogram table, thread-count reproducibility, traces, bad input.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99

args="platoon --cars 61 --transient 2000 --steps 20000 --replicas 6 --boot 20"
OMP_NUM_THREADS=1 "$JAMLAB" $args > p1.dat || fail "platoon on 1 thread failed"
OMP_NUM_THREADS=3 "$JAMLAB" $args > p3.dat || fail "platoon on 3 threads failed"
checks=$((checks + 2))
cmp -s p1.dat p3.dat || fail "platoon differs between 1 and 3 threads"
grep -q '^# columns: tau_lo tau_hi tau_mid count n_tau pdf$' p1.dat || fail "platoon: columns"
grep -q '^# fit mle [0-9.]* [0-9.]* ' p1.dat || fail "platoon: no likelihood fit"
grep -q '^# fit ls_n_tau [0-9.]* ' p1.dat || fail "platoon: no least-squares fit"
rerun_from_header p1.dat
# the counts add up to the number of intervals
total=$(sed -n 's/.*intervals: \([0-9]*\),.*/\1/p' p1.dat)
sum=$(awk '!/^#/ { s += $4 } END { print s }' p1.dat)
checks=$((checks + 1))
[ "$total" = "$sum" ] || fail "platoon: counts add up to $sum, not $total"

expect_status 0 "trace" -- platoon --cars 20 --steps 50 --trace tr.dat --trace-every 5
[ "$(grep -vc '^#' tr.dat)" -eq $((11 * 20)) ] || fail "trace: not 11 snapshots of 20 cars"
expect_status 0 "chaos" -- platoon --cars 30 --steps 3000 --chaos ch.dat --trace-every 10
grep -q '^# fit growth_precision ' ch.dat || fail "chaos: no growth rate"
grep -q '^# columns: t d_precision d_length$' ch.dat || fail "chaos: columns"

expect_bad_inputs <<'EOF_CASES'
alpha not below one|platoon --alpha 1
beta not above alpha|platoon --beta 0.4
gamma zero|platoon --gamma 0
v-lead above vmax|platoon --v-lead 5.5
v-lead not a number|platoon --v-lead nan
ring too short|platoon --cars 100 --length 300
unknown precision|platoon --precision half
fit window empty|platoon --fit-min 100 --fit-max 10
trace and chaos|platoon --trace a.dat --chaos b.dat
cars one|platoon --cars 1
replicas zero|platoon --replicas 0
too much work|platoon --cars 1000000 --steps 1000000000 --replicas 1000
EOF_CASES
finish
