#!/bin/bash
# One campaign of `rmdf fuzz` as a Slurm job array: task K of an array 0..M-1 runs shard K/M
# into its own file, resuming what an earlier (preempted, requeued, timed-out) run of the same
# task wrote.  Merge the shards afterwards with `rmdf fuzz-merge` (scripts/cluster/submit-slurm.sh
# submits both, the merge as a dependent job).
#
#   RMDF_CAMPAIGN=DIR sbatch --array=0-63 scripts/cluster/rmdf-fuzz.sbatch --cases 10000000 --seed 1 [fuzz options]
#
# Environment: RMDF_CAMPAIGN (the directory of the shard files, created; default
# rmdf-campaign-$SLURM_ARRAY_JOB_ID), RMDF (the rmdf binary; default `rmdf` on PATH).
# The task's exit code is rmdf's: 0 done, 8 stopped by SIGTERM/SIGINT (preemption, time
# limit: every complete line is kept and the requeued task resumes), others as in the README.
#SBATCH --job-name=rmdf-fuzz
#SBATCH --cpus-per-task=2
#SBATCH --requeue
#SBATCH --open-mode=append
#SBATCH --output=rmdf-fuzz-%A_%a.log
set -euo pipefail
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=0-(M-1) ...}"
m=${SLURM_ARRAY_TASK_COUNT:?}
if [ "${SLURM_ARRAY_TASK_MIN:-0}" -ne 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-0}" -ne $((m - 1)) ]; then
    echo "rmdf-fuzz.sbatch: the array must be 0-$((m - 1)) without gaps (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX}, $m tasks)" >&2
    exit 2
fi
k=$SLURM_ARRAY_TASK_ID
dir=${RMDF_CAMPAIGN:-rmdf-campaign-${SLURM_ARRAY_JOB_ID}}
mkdir -p "$dir"
exec "${RMDF:-rmdf}" fuzz "$@" --shard "$k/$m" --jobs "${SLURM_CPUS_PER_TASK:-1}" --resume --out "$dir/shard-$k-of-$m.jsonl"
