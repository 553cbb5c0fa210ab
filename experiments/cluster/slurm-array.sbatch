#!/usr/bin/env bash
# A grf-experiment batch as a Slurm job array: array task K runs shard K of N, every task
# writing into the same OUT on a shared filesystem; a job depending on the array merges them
# (experiments/CLUSTER.md). From the repository root, with the build on the shared filesystem:
#
#   array=$(sbatch --parsable --array=1-16 experiments/cluster/slurm-array.sbatch \
#             experiments/fig3-segregation.yaml /shared/results/fig3-segregation)
#   sbatch --dependency=afterany:$array --wrap \
#     "build/experiments/grf-experiment experiments/fig3-segregation.yaml --aggregate-only --out /shared/results/fig3-segregation"
#
# The merge exits 3 and names the missing runs if a task did not finish; resubmit those tasks
# with the same N (GRF_SHARDS=16, since a partial array's SLURM_ARRAY_TASK_COUNT is smaller):
#   sbatch --array=5,9 --export=ALL,GRF_SHARDS=16 experiments/cluster/slurm-array.sbatch EXP OUT
# (a rerun skips the shard's finished runs), then run the merge again.
#SBATCH --job-name=grf-experiment
#SBATCH --array=1-16
#SBATCH --cpus-per-task=8
#SBATCH --time=04:00:00
#SBATCH --output=grf-experiment-%A-%a.log
set -euo pipefail
usage="usage: sbatch --array=1-N slurm-array.sbatch EXPERIMENT.yaml OUT"
experiment=${1:?$usage}
out=${2:?$usage}
runner=${GRF_EXPERIMENT:-build/experiments/grf-experiment}
shards=${GRF_SHARDS:-$SLURM_ARRAY_TASK_COUNT}
# One run per thread: --jobs is the task's CPUs (the results do not depend on it).
"$runner" "$experiment" --out "$out" --quiet \
  --shard "${SLURM_ARRAY_TASK_ID}/${shards}" --jobs "${SLURM_CPUS_PER_TASK}"
