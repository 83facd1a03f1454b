#!/usr/bin/env bash
# Instructions per step on the host, deterministic: valgrind's callgrind
# counts the instructions of chutedyn_step_count for 2000 and 12000 steps;
# (I(12000) - I(2000)) / 10000 is the cost of one step (start-up, the first
# 2000 steps and exit cancel). Repeatable to the instruction for the same
# binary and inputs, whatever else the machine is doing.
#   bench/callgrind_counts.sh [BUILD_DIR]      (default build)
# steered: the simulator with control channels (chutedyn_step_count_steered).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
exe="$build/bench/chutedyn_step_count"
[ -x "$exe" ] || { echo "build $exe first (cmake --build $build --target chutedyn_step_count)"; exit 2; }
[ -x "${exe}_steered" ] || { echo "build ${exe}_steered first"; exit 2; }
count() {  # scalar steps case -> instructions
  local program=$exe
  [ "$3" = steered ] && program=${exe}_steered
  valgrind --tool=callgrind --callgrind-out-file=/dev/null "$program" "$1" "$2" "$3" 2>&1 |
    sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
printf '| scalar | case | instructions per step |\n| --- | --- | --- |\n'
for scalar in float double; do
  for case in typical worst steered; do
    a=$(count $scalar 2000 $case)
    b=$(count $scalar 12000 $case)
    printf '| %s | %s | %s |\n' "$scalar" "$case" "$(awk -v a="$a" -v b="$b" 'BEGIN { printf "%.1f", (b - a) / 10000 }')"
  done
done
