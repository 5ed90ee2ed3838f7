#!/bin/bash
# One task of a study's plan (DIR/tasks.csv): the array index is the task id. submit_study.sh
# submits it twice, the column preparations as one array and the collapses as a second array that
# starts after the first; it sets the variables below. A task whose output exists returns at once,
# so a resubmitted array redoes only what is missing.
#
# One core per task: a collapse on 2 threads is only 1.15-1.25x faster (README, "Speed"), so a
# study gets more done with one collapse per core. Memory: submit_study.sh asks for the largest
# memory_mb of tasks.csv (the engine's own estimate). Time: GC_TIME (default 02:00:00; the longest
# run of the 2000-grain Table 4.1 grid, a = 22.5 at 0.1 g0, took 225 s here).
# Checkpoint: 120 s before the time limit Slurm sends SIGTERM; the collapse writes its checkpoint and
# exits 4, and the next submission goes on from it. B: signals the batch shell, which the exec below
# makes the tool itself (without B: only job steps started by srun are signalled).
#SBATCH --job-name=gc_task
#SBATCH --cpus-per-task=1
#SBATCH --signal=B:TERM@120
set -euo pipefail
: "${GC_STUDY:?set by submit_study.sh}" "${GC_SCENE:?}" "${GC_OUT:?}"
# GC_STUDY_ARGS (e.g. --quick) is split into words on purpose.
# shellcheck disable=SC2086
exec "$GC_STUDY" "$GC_SCENE" --out "$GC_OUT" ${GC_STUDY_ARGS:-} --task "$SLURM_ARRAY_TASK_ID"
