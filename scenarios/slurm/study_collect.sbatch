#!/bin/bash
# The last step of a study on Slurm: DIR/summary.csv from the finished runs. It fails (and its log
# names them) when tasks are missing or failed; submit_study.sh again submits only those.
#SBATCH --job-name=gc_collect
#SBATCH --cpus-per-task=1
set -euo pipefail
: "${GC_STUDY:?set by submit_study.sh}" "${GC_SCENE:?}" "${GC_OUT:?}"
# shellcheck disable=SC2086
exec "$GC_STUDY" "$GC_SCENE" --out "$GC_OUT" ${GC_STUDY_ARGS:-} --collect
