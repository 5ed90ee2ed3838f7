#!/bin/bash
# The quick gravity study through a real Slurm, against the same study run locally.
#
#   tests/slurm/run_study_on_slurm.sh [BUILD_DIR]      (as root, on a Debian 12 machine)
#
# Installs slurm-wlm and munge (apt-get), builds the tool if BUILD_DIR (default build/) has no
# gravity_study, writes a one-node Slurm configuration for this host (2 CPUs) in a fresh folder,
# starts munged, slurmctld and slurmd on their own socket, ports and pid files there, submits
# scenarios/scenes/gravity_study_quick.toml with scenarios/slurm/submit_study.sh (preparations and
# collapses as job arrays, then collect), waits, and compares summary.csv with a local run of the
# same study row by row, every column but wall_s and us_per_grain_step. One collapse is sent
# SIGTERM by the scheduler while it runs (scancel --signal=TERM --batch: what study_task.sbatch's
# --signal=B:TERM@120 sends before a time limit): it must write a checkpoint and exit, collect must
# name it, and submitting again must submit it alone and go on from the checkpoint to the local
# run's row. It stops the daemons it
# started, by their pid files, however it ends. Not part of ctest (it needs root and installs
# packages); exit 0 when the two summaries agree.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(realpath -m "${1:-$root/build}")
export DEBIAN_FRONTEND=noninteractive

if ! command -v slurmctld > /dev/null || ! command -v munged > /dev/null; then
  apt-get update > /dev/null
  apt-get install -y slurm-wlm munge > /dev/null
fi
if [ ! -x "$build/scenarios/gravity_study" ]; then
  # The packages of the README's test command, then the build.
  packages=$(awk '/<!-- test command -->/{getline; getline; print; exit}' "$root/README.md" | sed 's/ && cmake.*//')
  bash -euo pipefail -c "$packages"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release && cmake --build "$build" -j2
fi

work=$(mktemp -d /tmp/gc_slurm.XXXXXX)
host=$(hostname -s)
mkdir -p "$work/state" "$work/spool" "$work/munge"
started=()
stop_daemons() {
  for name in slurmd slurmctld munged; do
    if [ -f "$work/$name.pid" ]; then
      kill "$(cat "$work/$name.pid")" 2> /dev/null && echo "stopped $name" || true
    fi
  done
}
trap stop_daemons EXIT

# munge: a key of our own, a socket of our own (no system munged is touched).
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
munged --force --key-file="$work/munge/munge.key" --socket="$work/munge/socket" \
  --pid-file="$work/munged.pid" --log-file="$work/munged.log" --seed-file="$work/munge/seed"

cat > "$work/slurm.conf" << EOF
ClusterName=gc_test
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$work/munge/socket
CredType=cred/munge
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
SlurmctldPort=${GC_SLURMCTLD_PORT:-16817}
SlurmdPort=${GC_SLURMD_PORT:-16818}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
NodeName=$host NodeAddr=127.0.0.1 CPUs=2 RealMemory=4000 State=UNKNOWN
PartitionName=gc_test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
slurmctld -f "$SLURM_CONF"
slurmd -f "$SLURM_CONF"
for _ in $(seq 60); do
  sinfo -h -o %T 2> /dev/null | grep -q idle && break
  sleep 1
done
sinfo

scene="$root/scenarios/scenes/gravity_study_quick.toml"
study="$build/scenarios/gravity_study"
echo "--- local run"
start=$(date +%s)
"$study" "$scene" --out "$work/local" --threads 2 | tail -2
echo "local: $(($(date +%s) - start)) s"

echo "--- Slurm run, collapse task 5 sent the time limit's SIGTERM while it runs"
# The watcher signals array element 5 of the collapses as soon as its collapse has begun, as the
# time limit would: it must checkpoint, the collect step must then fail naming it, and a second
# submission must submit that task alone and resume it.
(
  for _ in $(seq 600); do
    id=$(squeue -h -n gc_collapse -t R -o %i 2> /dev/null | grep '_5$' || true)
    run=$(awk -F, '$1 == 5 { print $11 }' "$work/slurm_study/tasks.csv" 2> /dev/null || true)
    if [ -n "$id" ] && [ -n "$run" ] && [ -e "$work/slurm_study/$run/origin.txt" ]; then  # its collapse has begun
      scancel --signal=TERM --batch "$id" && echo "watcher: sent SIGTERM to $id while it ran"
      exit 0
    fi
    sleep 0.2
  done
  echo "watcher: task 5 never ran"
) &
watcher=$!
start=$(date +%s)
set +e
GC_WAIT=1 GC_TIME=00:30:00 "$root/scenarios/slurm/submit_study.sh" "$study" "$scene" "$work/slurm_study"
first=$?
set -e
wait $watcher
echo "first submission: $(($(date +%s) - start)) s, collect exit code $first"
cat "$work"/slurm_study/slurm/collect_*.log
killed_run=$(awk -F, '$1 == 5 { print $11 }' "$work/slurm_study/tasks.csv")
echo "left by the cancelled task in $killed_run: $(ls "$work/slurm_study/$killed_run" 2>&1 | tr '\n' ' ')"
if [ "$first" -eq 0 ] || [ -e "$work/slurm_study/$killed_run/summary.csv" ]; then
  echo "FAIL: the signalled task left a result, or collect did not notice it"
  exit 1
fi
if [ ! -e "$work/slurm_study/$killed_run/checkpoint.bin" ]; then
  echo "FAIL: the signalled task left no checkpoint"
  exit 1
fi

echo "--- resubmitted: only what is missing"
start=$(date +%s)
set +e
GC_WAIT=1 GC_TIME=00:30:00 "$root/scenarios/slurm/submit_study.sh" "$study" "$scene" "$work/slurm_study" | tee "$work/second.txt"
code=${PIPESTATUS[0]}
set -e
echo "second submission: $(($(date +%s) - start)) s, collect exit code $code"
grep -q '^collapses \[5\]' "$work/second.txt" || { echo "FAIL: the second submission was not task 5 alone"; exit 1; }
if grep -q '^preparations' "$work/second.txt"; then echo "FAIL: columns prepared again"; exit 1; fi
echo "task logs: $(ls "$work/slurm_study/slurm" | grep -vc collect)"

# Every column but the measured times, found by name in the header.
strip() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) if ($i == "wall_s" || $i == "us_per_grain_step") drop[i] = 1 }
           { line = ""; for (i = 1; i <= NF; ++i) if (!(i in drop)) line = line (line == "" ? "" : ",") $i; print line }' "$1"
}
if [ "$code" -eq 0 ] && diff <(strip "$work/local/summary.csv") <(strip "$work/slurm_study/summary.csv"); then
  rows=$(($(wc -l < "$work/local/summary.csv") - 1))
  columns=$(head -1 "$work/local/summary.csv" | tr , '\n' | wc -l)
  echo "PASS: Slurm's summary.csv equals the local run's: $rows rows, $columns columns, all but wall_s and us_per_grain_step compared"
  exit 0
fi
echo "FAIL: the summaries differ (or collect failed); logs in $work"
exit 1
