#!/bin/bash
# examples/cluster's scripts with Slurm's job-array environment set by hand:
#   cluster_scripts.sh CLI SCRIPTS CASE DIR
# Three tasks of an array 0-2 and the merge give the unsharded campaign's CSV
# and summary byte for byte, and with CHUTEDYN_SUMMARY=1 its summary report;
# a task outside an array, or of an array that does not start at 0, is
# refused (exit 2); a missing shard fails the merge by name.
set -u
cli=$1 scripts=$2 case_file=$3 dir=$4
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$dir" && mkdir -p "$dir" || fail "cannot create $dir"
export CHUTEDYN=$cli
# The three tasks of the array 0-2 into OUT, each writing OUT/KIND-K-of-3.
run_tasks() {  # OUT KIND
  for k in 0 1 2; do
    SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_MAX=2 \
      SLURM_CPUS_PER_TASK=1 "$scripts/campaign.sbatch" "$case_file" 10 "$1" --duration 4 \
      > "$dir/$2-task$k.log" 2>&1 || { cat "$dir/$2-task$k.log"; fail "$2 task $k exited $?"; }
    [ -s "$1/$2-$k-of-3" ] || fail "$2 task $k wrote nothing"
  done
}
out=$dir/out
run_tasks "$out" shard
"$scripts/merge.sbatch" "$out" 3 > "$dir/merge.log" 2>&1 || { cat "$dir/merge.log"; fail "merge exited $?"; }
"$cli" montecarlo "$case_file" --runs 10 --duration 4 -o "$dir/whole.csv" > "$dir/whole.txt" 2>/dev/null ||
  fail "the unsharded campaign exited $?"
cmp "$dir/whole.csv" "$out/campaign.csv" || fail "the merged CSV differs from the unsharded"
cmp "$dir/whole.txt" "$out/campaign.txt" || fail "the merged summary differs from the unsharded"
cat "$out/campaign.txt"
# Refusals.
"$scripts/campaign.sbatch" "$case_file" 10 "$out" > "$dir/none.log" 2>&1
[ $? -eq 2 ] || fail "a task outside an array was not refused"
grep -q "not a task of a job array" "$dir/none.log" || fail "no reason for the refusal"
SLURM_ARRAY_TASK_ID=1 SLURM_ARRAY_TASK_COUNT=3 SLURM_ARRAY_TASK_MIN=1 SLURM_ARRAY_TASK_MAX=3 \
  "$scripts/campaign.sbatch" "$case_file" 10 "$out" > "$dir/from1.log" 2>&1
[ $? -eq 2 ] || fail "an array 1-3 was not refused"
grep -q "the array must be 0-(M-1)" "$dir/from1.log" || fail "no reason for the array's refusal"
rm "$out/shard-1-of-3"
"$scripts/merge.sbatch" "$out" 3 > "$dir/missing.log" 2>&1 && fail "a merge with a shard missing succeeded"
grep -q "shard-1-of-3: cannot open" "$dir/missing.log" || { cat "$dir/missing.log"; fail "the missing shard is not named"; }
# Summaries (CHUTEDYN_SUMMARY=1): the tasks write summaries, the merge the
# campaign's, whose report is the unsharded --summary's but for the shard
# count it names.
export CHUTEDYN_SUMMARY=1
sum=$dir/sum
run_tasks "$sum" summary
"$scripts/merge.sbatch" "$sum" 3 > "$dir/summerge.log" 2>&1 || { cat "$dir/summerge.log"; fail "summary merge exited $?"; }
head -n 1 "$sum/campaign.sum" | grep -qx "chutedyn-montecarlo-summary 1" || fail "no merged summary"
grep -q "^runs: 10 flown, 10 ok, 0 failed" "$sum/campaign.txt" || { cat "$sum/campaign.txt"; fail "the merged report"; }
"$cli" montecarlo "$case_file" --runs 10 --duration 4 --summary "$dir/whole.sum" > "$dir/whole-sum.txt" 2>/dev/null ||
  fail "the unsharded summary exited $?"
diff <(grep -v "^# 10 runs" "$dir/whole-sum.txt") <(grep -v "^# 10 runs" "$sum/campaign.txt") ||
  fail "the merged report differs from the unsharded summary's"
echo "PASS"
