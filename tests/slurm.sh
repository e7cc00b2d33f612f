#!/bin/sh
# SPDX-License-Identifier: MIT
# slurm.sh -- a real single-node Slurm, started here (private munged, slurmctld
# and slurmd; configuration, key, sockets, spool, state and logs in the
# temporary directory; ports of their own), runs a job array of three
# transient shards and a merge job that depends on it; the merged table must
# be byte-identical to one run. Then one shard is lost and resubmitted alone,
# as the README tells a user to. Skips (77) without root, without Slurm or
# munge, without 'jamlab merge', or when the daemons do not come up.
# Everything started here is stopped on any exit (also on failure or a
# signal); nothing is left behind.
. "${srcdir:-.}/tests/cli-lib.sh"

skip() { echo "SKIP: $*"; exit 77; }

# the daemons and the jobs carry SLURM_CONF=$conf in their environment (this
# shell does not export it): that is how the clean-up finds their processes
conf=
pids=
cleanup() {
  trap '' INT TERM HUP
  if [ -n "$conf" ]; then
    # cancel the jobs while slurmd is up (a slurmstepd outlives 'scontrol
    # shutdown' and ignores SIGTERM), then stop the daemons
    sl timeout 10 scancel --user="$(id -un)" >/dev/null 2>&1
    n=0
    while [ "$n" -lt 20 ] && [ -n "$(sl timeout 5 squeue -h -o %i 2>/dev/null)" ]; do
      sleep 0.5; n=$((n + 1))
    done
    sl timeout 10 scontrol shutdown >/dev/null 2>&1
  fi
  for p in $pids; do
    n=0
    while [ "$n" -lt 20 ] && kill -0 "$p" 2>/dev/null; do sleep 0.5; n=$((n + 1)); done
    kill -KILL "$p" 2>/dev/null
  done
  if [ -n "$conf" ]; then
    for d in /proc/[0-9]*; do
      { tr '\0' '\n' < "$d/environ" | grep -qxF "SLURM_CONF=$conf"; } 2>/dev/null &&
        kill -KILL "${d#/proc/}" 2>/dev/null
    done
  fi
  if [ -n "$mungepid" ]; then
    kill "$mungepid" 2>/dev/null
    n=0
    while [ "$n" -lt 20 ] && kill -0 "$mungepid" 2>/dev/null; do sleep 0.5; n=$((n + 1)); done
    kill -KILL "$mungepid" 2>/dev/null
  fi
  rm -rf "$tmp"
}
mungepid=
trap 'st=$?; cleanup; exit $st' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
trap 'exit 129' HUP

# sl CMD...: run a Slurm client or daemon against the private cluster
sl() { env SLURM_CONF="$conf" "$@"; }

[ "$(id -u)" -eq 0 ] || skip "not root (slurmd must run as root)"
for t in munged slurmctld slurmd sbatch scontrol scancel squeue sinfo timeout; do
  command -v "$t" >/dev/null 2>&1 || skip "no $t"
done
"$JAMLAB" merge --help >/dev/null 2>&1 || skip "no merge command"

host=$(hostname -s 2>/dev/null || uname -n) && host=${host%%.*}
[ -n "$host" ] || skip "no host name"
sock=$tmp/munge/socket
[ "${#sock}" -le 100 ] || skip "temporary directory's path too long for a socket"
mkdir "$tmp/munge" "$tmp/spool" "$tmp/state" "$tmp/log" "$tmp/work" || exit 99
chmod 700 "$tmp/munge"

# a free port pair (slurmctld, slurmd) that no system Slurm uses
listening=$(cat /proc/net/tcp /proc/net/tcp6 2>/dev/null |
  awk '$4 == "0A" { split($2, a, ":"); print a[2] }')
port=$((20000 + ($$ % 4000) * 2))
tries=0
while printf '%s\n' "$listening" | grep -qix -e "$(printf %04X "$port")" \
        -e "$(printf %04X $((port + 1)))"; do
  port=$((port + 2)); tries=$((tries + 1))
  [ "$tries" -lt 100 ] || skip "no free port pair"
done

# munge: a private key and socket
dd if=/dev/urandom of="$tmp/munge/key" bs=1024 count=1 2>/dev/null || exit 99
chmod 600 "$tmp/munge/key"
munged -F -f --key-file="$tmp/munge/key" --socket="$sock" \
  --pid-file="$tmp/munge/pid" --log-file="$tmp/munge/log" \
  --seed-file="$tmp/munge/seed" > "$tmp/log/munged.out" 2>&1 &
mungepid=$!

# the node as slurmd sees it (CPUs, sockets, cores, threads, RealMemory)
node=$(slurmd -C 2>/dev/null | sed -n 's/^NodeName=[^ ]* //p' | head -n 1)
[ -n "$node" ] || skip "slurmd -C describes no node"

conf=$tmp/slurm.conf
cat > "$conf" <<EOF
ClusterName=jamlabtest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$sock
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
DependencyParameters=kill_invalid_depend
ReturnToService=2
MailProg=/bin/true
NodeName=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=jam Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF

n=0
until [ -S "$sock" ]; do
  kill -0 "$mungepid" 2>/dev/null && [ "$n" -lt 100 ] ||
    skip "munged did not start: $(tail -n 1 "$tmp/munge/log" "$tmp/log/munged.out" 2>/dev/null | tr '\n' ' ')"
  sleep 0.1; n=$((n + 1))
done
t0=$(date +%s)
env SLURM_CONF="$conf" slurmctld -D -f "$conf" > "$tmp/log/slurmctld.out" 2>&1 &
pids=$!
env SLURM_CONF="$conf" slurmd -D -f "$conf" -N "$host" > "$tmp/log/slurmd.out" 2>&1 &
pids="$pids $!"
until [ "$(sl timeout 5 sinfo -h -n "$host" -o %t 2>/dev/null)" = idle ]; do
  for p in $pids; do
    kill -0 "$p" 2>/dev/null ||
      skip "a Slurm daemon died: $(tail -n 1 "$tmp/log/slurmctld.log" "$tmp/log/slurmd.log" 2>/dev/null | grep . | tail -n 1)"
  done
  [ $(($(date +%s) - t0)) -lt 90 ] || skip "Slurm did not come up within 90 s"
  sleep 1
done
echo "Slurm is up after $(($(date +%s) - t0)) s (ports $port, $((port + 1)))"

# wait_job ID SECONDS: wait (in this shell, so that a signal stops the test
# at once) until job ID, every task of an array, has ended or SECONDS have
# passed; sets states to its job states, one line per task
wait_job() {
  end=$(($(date +%s) + $2))
  while :; do
    states=$(sl timeout 10 scontrol -o show job "$1" 2>/dev/null |
      sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p')
    printf '%s\n' "$states" | grep -q -e PENDING -e RUNNING -e CONFIGURING \
      -e COMPLETING -e SUSPENDED -e REQUEUE -e RESIZING -e '^$' || return 0
    [ "$(date +%s)" -lt "$end" ] || { [ "$2" -eq 0 ] || states="$states TIMEOUT(test)"; return 0; }
    sleep 1
  done
}

# the job scripts, as the README gives them
args="transient -L 100,200 -r 0.1:0.5:0.2 -n 40 --seed 7"
cd "$tmp/work" || exit 99
cat > shard.sbatch <<EOF
#!/bin/sh
#SBATCH --job-name=jam-shard
#SBATCH --cpus-per-task=1
#SBATCH --output=shard.%a.log
N=3
exec "\$JAMLAB" $args --shard "\$SLURM_ARRAY_TASK_ID/\$N" \\
  --part "part.\$SLURM_ARRAY_TASK_ID" --resume -j "\$SLURM_CPUS_PER_TASK"
EOF
cat > merge.sbatch <<EOF
#!/bin/sh
#SBATCH --job-name=jam-merge
#SBATCH --output=merge.log
"\$JAMLAB" merge --status part.* > status.txt &&
  exec "\$JAMLAB" merge -o merged.dat part.*
EOF
export JAMLAB

"$JAMLAB" $args > one.dat 2> one.err || fail "the unsharded run failed: $(cat one.err)"

# submit_and_merge ARRAY WHAT: the shards ARRAY, the merge after them
submit_and_merge() {
  checks=$((checks + 1))
  jid=$(sl timeout 30 sbatch --parsable --chdir="$tmp/work" --array="$1" shard.sbatch 2> sbatch.err) ||
    { fail "$2: sbatch of the shards: $(cat sbatch.err)"; return 1; }
  jid=${jid%%;*}
  mid=$(sl timeout 30 sbatch --parsable --chdir="$tmp/work" --dependency=afterok:"$jid" \
    merge.sbatch 2> sbatch.err) ||
    { fail "$2: sbatch of the merge: $(cat sbatch.err)"; return 1; }
  mid=${mid%%;*}
  wait_job "$mid" 120
  [ "$states" = COMPLETED ] || {
    s=$states; wait_job "$jid" 0
    fail "$2: merge job $mid: $s; shards: $(echo $states) $(cat shard.*.log merge.log 2>/dev/null)"
    return 1
  }
  wait_job "$jid" 10
  [ "$(printf '%s\n' "$states" | sort -u)" = COMPLETED ] || fail "$2: shard job $jid: $(echo $states)"
  cmp -s merged.dat one.dat ||
    fail "$2: the merged table differs from one run: $(cmp merged.dat one.dat 2>&1)"
  return 0
}

t1=$(date +%s)
submit_and_merge 0-2 "job array of 3 shards"
echo "array of 3 shards and merge: $(($(date +%s) - t1)) s"

# a lost shard: merge --status names it, resubmitting that task alone completes
# the set (N is in the script: SLURM_ARRAY_TASK_COUNT would say 1 now)
checks=$((checks + 1))
rm -f merged.dat part.1
"$JAMLAB" merge --status part.* > status.txt 2>&1
st=$?
[ "$st" -eq 1 ] || fail "merge --status without part.1: exit $st, want 1"
grep -q 1 status.txt || fail "merge --status does not name shard 1: $(cat status.txt)"
t1=$(date +%s)
submit_and_merge 1 "shard 1 resubmitted"
echo "one shard resubmitted and merge: $(($(date +%s) - t1)) s"

finish
