#!/bin/sh
# SPDX-License-Identifier: MIT
# cli-mpi.sh -- an MPI build under mpiexec: 1-3 ranks x 1-2 threads give one process's bytes; failures end the job once.
. "${srcdir:-.}/tests/cli-lib.sh"
cd "$tmp" || exit 99

# JAM_MPI and MPIEXEC come from the harness (tests/local.mk, ./configure --with-mpi).
if [ "${JAM_MPI:-no}" != yes ]; then
  echo "SKIP: jamlab is built without MPI (./configure --with-mpi)"
  exit 77
fi
if [ -z "${MPIEXEC:-}" ] || ! command -v "$MPIEXEC" > /dev/null 2>&1; then
  echo "SKIP: no MPI launcher (MPIEXEC=$MPIEXEC)"
  exit 77
fi
# Which MPI: Open MPI's launcher needs --oversubscribe for more ranks than
# cores, -q to leave out its own block of text about a non-zero exit
# status, and these as root (also for the wrong-launcher check below).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if "$MPIEXEC" --version 2>&1 | grep -qi 'open mpi\|openrte'; then
  impl=openmpi
  launch="$MPIEXEC --oversubscribe -q"
  other=mpiexec.hydra
else
  impl=mpich
  launch=$MPIEXEC
  other=mpiexec.openmpi
fi
echo "cli-mpi: $impl, $MPIEXEC"

# same_bytes R T NAME -- ARGS: mpiexec -n R jamlab ARGS -j T writes to
# standard output the bytes of jamlab ARGS -j T run alone (no launcher:
# the one-process path, as in a build without MPI), and prints nothing else
# but a binding warning.
same_bytes() {
  r=$1 t=$2 name=$3; shift 4
  checks=$((checks + 1))
  "$JAMLAB" "$@" -j "$t" > "$name.one" 2> "$name.err1" || { fail "$name: the one run failed"; return; }
  # shellcheck disable=SC2086
  $launch -n "$r" "$JAMLAB" "$@" -j "$t" > "$name.mpi" 2> "$name.err" ||
    { fail "$name: $r ranks x $t threads failed: $(cat "$name.err")"; return; }
  cmp -s "$name.one" "$name.mpi" || fail "$name: $r ranks x $t threads differ from one process"
  if grep -v 'warning: ' "$name.err" | grep -q .; then
    fail "$name: $r ranks x $t threads printed: $(cat "$name.err")"
  fi
}

T="transient -L 60,100 -r 0.1:0.9:0.2 -n 14 --seed 11"
for r in 1 2 3; do
  for t in 1 2; do
    # shellcheck disable=SC2086
    same_bytes "$r" "$t" "tr$r.$t" -- $T
  done
done
# the disturbance's statistics; flow, with noise; the open road's variants; platoon
same_bytes 3 1 damage -- transient -L 80 -r 0.3,0.6 -n 10 --damage-stats --vmax 2
same_bytes 2 2 flow -- flow -L 200 -r 0.1:0.5:0.2 -n 5 --vmax 2
same_bytes 3 1 noisy -- flow -L 150 -r 0.1,0.3 -n 4 --p 0.3 --vmax 3 --steps 400 --seed 5
same_bytes 3 2 variants -- open --variants -n 3 -L 60 -t 150
same_bytes 2 1 platoon -- platoon -N 20 --length 1000 --transient 500 --steps 8000 --replicas 5
# more ranks than tasks: the empty ranks take part in the gather
same_bytes 3 1 few -- transient -L 50 -r 0.5 -n 2 --seed 2
# the gather in rounds of 7 bytes (as one of more than 2 GiB travels)
JAM_MPI_CHUNK=7 same_bytes 3 1 rounds -- $T
unset JAM_MPI_CHUNK
# -o FILE: rank 0 alone writes it (the file's name is in its header: the
# same name in two directories)
checks=$((checks + 1))
mkdir one three
# shellcheck disable=SC2086
(cd three && $launch -n 3 "$JAMLAB" $T -j 1 -o t.dat 2> ../file.err) ||
  fail "-o under 3 ranks: $(cat file.err)"
# shellcheck disable=SC2086
(cd one && "$JAMLAB" $T -j 1 -o t.dat)
cmp -s one/t.dat three/t.dat || fail "-o under 3 ranks: the file differs from one process's"
[ "$(ls three)" = t.dat ] || fail "-o under 3 ranks: left $(ls three)"

# A bad option under 3 ranks: exit 2, one line on stderr.
checks=$((checks + 1))
$launch -n 3 "$JAMLAB" transient --no-such-option > bad.out 2> bad.err
got=$?
[ "$got" -eq 2 ] || fail "a bad option under 3 ranks: exit $got, want 2"
[ "$(wc -l < bad.err)" -eq 1 ] || fail "a bad option under 3 ranks: not one line: $(cat bad.err)"
[ -s bad.out ] && fail "a bad option under 3 ranks printed on stdout"

# SIGTERM to the launcher during a long run: one message, no output file,
# a failing exit status within a few seconds. Open MPI's launcher forwards
# the signal and exits 1 itself; MPICH's hydra forwards it and exits with
# the ranks' 143, except that it sometimes reports 0 instead (a known race
# of hydra's, pmodels/mpich issue 7057), so 0 is not a failure there.
checks=$((checks + 1))
$launch -n 2 "$JAMLAB" transient -L 1000 -r 0.1:0.9:0.1 -n 20000 -u left -j 1 -o out.dat \
  2> term.err &
pid=$!
sleep 2
t0=$(date +%s%N)
kill -TERM "$pid"
n=0
while kill -0 "$pid" 2>/dev/null && [ "$n" -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
got=$?
ms=$(( ($(date +%s%N) - t0) / 1000000 ))
case $impl.$got in
  openmpi.1 | mpich.143 | mpich.0) ;;
  *) fail "SIGTERM to $MPIEXEC: exit $got" ;;
esac
[ "$ms" -le 5000 ] || fail "SIGTERM to $MPIEXEC: took $ms ms"
ls | grep -q '^out\.dat' && fail "SIGTERM to $MPIEXEC: left $(ls | grep '^out\.dat')"
[ "$(cat term.err)" = "jamlab transient: stopped by SIGTERM; no output written" ] ||
  fail "SIGTERM to $MPIEXEC: $(cat term.err)"

# A rank killed outright (SIGKILL: the launcher ends the job): rank 0 holds
# its table in memory until the end, so no file, not even a temporary one,
# exists during the run or after it.
checks=$((checks + 1))
$launch -n 2 "$JAMLAB" transient -L 1000 -r 0.1:0.9:0.1 -n 20000 -u left -j 1 -o kill.dat \
  2> kill.err &
pid=$!
sleep 2
ls | grep -q '^kill\.dat' && fail "an MPI run with -o: $(ls | grep '^kill\.dat') exists during the run"
victim=$(pgrep -n -f 'jamlab transient -L 1000 -r 0.1:0.9:0.1 -n 20000 -u left -j 1 -o kill.dat')
[ -n "$victim" ] && kill -KILL "$victim"
n=0
while kill -0 "$pid" 2>/dev/null && [ "$n" -lt 100 ]; do sleep 0.1; n=$((n + 1)); done
kill -KILL "$pid" 2>/dev/null
wait "$pid"
sleep 0.5
ls | grep -q '^kill\.dat' && fail "a rank killed: left $(ls | grep '^kill\.dat')"

# Another MPI's launcher: each process would find itself alone and print
# the whole table; it is refused once, exit 1.
if command -v "$other" > /dev/null 2>&1; then
  checks=$((checks + 1))
  if [ "$impl" = openmpi ]; then wrong="$other -n 3"; else wrong="$other --oversubscribe -q -n 3"; fi
  $wrong "$JAMLAB" $T > wrong.out 2> wrong.err
  got=$?
  [ "$got" -eq 1 ] || fail "under $other: exit $got, want 1"
  [ -s wrong.out ] && fail "under $other: printed a table"
  grep -q 'the launcher belongs to another MPI' wrong.err || fail "under $other: $(cat wrong.err)"
  [ "$(grep -c '^jamlab' wrong.err)" -eq 1 ] || fail "under $other: not one message: $(cat wrong.err)"
else
  echo "cli-mpi: no $other, the wrong-launcher check is skipped"
fi

finish
