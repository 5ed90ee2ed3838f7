#!/bin/bash
# Submits a study to Slurm:  submit_study.sh STUDY SCENE DIR [study options, e.g. --quick]
#   STUDY  the study executable (build/scenarios/gravity_study or shape_study)
#   SCENE  its scene file;  DIR  the study folder, on a file system every node sees
#
# It plans the study (STUDY SCENE --out DIR --plan: DIR/tasks.csv, DIR/todo.txt) and submits what
# is still to do: the column preparations as one array, the collapses as a second array after it
# (afterany: a collapse whose column failed prepares it itself, or fails saying why), then the
# collect step. Run it again after a failure, a time limit or a preemption: only the missing tasks
# are submitted. Logs: DIR/slurm/<job>_<task>.log.
#
# Settings (environment): GC_MAX_AT_ONCE tasks running at once (default 64), GC_TIME time limit per
# task (default 02:00:00), GC_SBATCH_ARGS more sbatch options (e.g. "--partition=short
# --account=me"), GC_WAIT=1 to wait for the collect step and exit with its code.
set -euo pipefail
if [ $# -lt 3 ]; then
  sed -n '2,4p' "$0" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
study=$(realpath "$1")
scene=$(realpath "$2")
out=$(realpath -m "$3")
shift 3
args="$*"

# shellcheck disable=SC2086
"$study" "$scene" --out "$out" $args --plan
prepare=$(sed -n 's/^prepare=//p' "$out/todo.txt")
collapse=$(sed -n 's/^collapse=//p' "$out/todo.txt")
mem_mb=$(awk -F, 'NR > 1 && $12 + 0 > m { m = $12 + 0 } END { print m }' "$out/tasks.csv")
mkdir -p "$out/slurm"

# shellcheck disable=SC2206
common=(--parsable --mem="${mem_mb}M" --time="${GC_TIME:-02:00:00}" --output="$out/slurm/%A_%a.log"
        --export="ALL,GC_STUDY=$study,GC_SCENE=$scene,GC_OUT=$out,GC_STUDY_ARGS=$args" ${GC_SBATCH_ARGS:-})
at_once=${GC_MAX_AT_ONCE:-64}
after=()
if [ -n "$prepare" ]; then
  job=$(sbatch "${common[@]}" --job-name=gc_prepare --array="$prepare%$at_once" "$here/study_task.sbatch")
  echo "preparations [$prepare]: job $job"
  after=(--dependency="afterany:$job")
fi
if [ -n "$collapse" ]; then
  job=$(sbatch "${common[@]}" "${after[@]}" --job-name=gc_collapse --array="$collapse%$at_once" "$here/study_task.sbatch")
  echo "collapses [$collapse]: job $job"
  after=(--dependency="afterany:$job")
fi
wait_flag=()
[ "${GC_WAIT:-0}" = 1 ] && wait_flag=(--wait)
set +e
job=$(sbatch "${common[@]}" "${after[@]}" "${wait_flag[@]}" --output="$out/slurm/collect_%j.log" "$here/study_collect.sbatch")
code=$?
set -e
echo "collect: job ${job%%;*} (writes $out/summary.csv)"
exit $code
