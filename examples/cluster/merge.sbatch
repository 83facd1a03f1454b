#!/bin/bash
# The merge of a campaign's M shards (examples/cluster/README.md): run it
# after the array (--dependency=afterok:ARRAY_JOB_ID). Writes OUT/campaign.csv
# and the summary OUT/campaign.txt, exactly those of the unsharded campaign;
# a missing or foreign shard fails the job with its name. With
# CHUTEDYN_SUMMARY=1 the shards' summaries instead, into OUT/campaign.sum
# and the report OUT/campaign.txt.
#
#   sbatch --dependency=afterok:$array merge.sbatch OUT M [merge options...]
#SBATCH --job-name=chutedyn-merge
#SBATCH --cpus-per-task=1
#SBATCH --output=chutedyn-merge-%j.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --dependency=afterok:ARRAY merge.sbatch OUT M [merge options...]" >&2
  exit 2
fi
out=$1 m=$2
shift 2
kind=shard merged=$out/campaign.csv
if [ "${CHUTEDYN_SUMMARY:-0}" = 1 ]; then
  kind=summary merged=$out/campaign.sum
fi
shards=()
for ((k = 0; k < m; ++k)); do
  shards+=("$out/$kind-$k-of-$m")
done
"${CHUTEDYN:-chutedyn}" merge "${shards[@]}" -o "$merged" "$@" > "$out/campaign.txt"
cat "$out/campaign.txt"
