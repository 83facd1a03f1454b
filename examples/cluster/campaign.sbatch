#!/bin/bash
# One shard of a Monte Carlo campaign per task of a Slurm job array
# (examples/cluster/README.md). Task K of an array of M (--array=0-(M-1))
# flies runs K, K+M, K+2M, ... of the campaign into OUT/shard-K-of-M.
#
#   sbatch --array=0-3 campaign.sbatch CASE RUNS OUT [montecarlo options...]
#
# CHUTEDYN: the chutedyn program (default: chutedyn on the PATH).
# CHUTEDYN_SUMMARY=1: a summary of the shard instead of its runs
# (montecarlo --summary, for campaigns beyond 10^6 runs), into
# OUT/summary-K-of-M.
#SBATCH --job-name=chutedyn-campaign
#SBATCH --cpus-per-task=2
#SBATCH --output=chutedyn-campaign-%A_%a.log
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: sbatch --array=0-(M-1) campaign.sbatch CASE RUNS OUT [montecarlo options...]" >&2
  exit 2
fi
case_file=$1 runs=$2 out=$3
shift 3
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ] || [ -z "${SLURM_ARRAY_TASK_COUNT:-}" ]; then
  echo "campaign.sbatch: not a task of a job array: submit with sbatch --array=0-(M-1)" >&2
  exit 2
fi
k=$SLURM_ARRAY_TASK_ID m=$SLURM_ARRAY_TASK_COUNT
min=${SLURM_ARRAY_TASK_MIN:-0}
if [ "$min" != 0 ] || [ "${SLURM_ARRAY_TASK_MAX:-$((m - 1))}" != $((m - 1)) ]; then
  echo "campaign.sbatch: the array must be 0-(M-1) with no step (got ${min}-${SLURM_ARRAY_TASK_MAX:-?})" >&2
  exit 2
fi
mkdir -p "$out"
if [ "${CHUTEDYN_SUMMARY:-0}" = 1 ]; then
  target=(--summary "$out/summary-$k-of-$m")
else
  target=(-o "$out/shard-$k-of-$m")
fi
exec "${CHUTEDYN:-chutedyn}" montecarlo "$case_file" --runs "$runs" \
  --threads "${SLURM_CPUS_PER_TASK:-1}" --shard "$k/$m" "${target[@]}" "$@"
