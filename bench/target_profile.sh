#!/usr/bin/env bash
# Where a step's instructions go on the emulated Cortex-M: runs
# bench/target/step_profile.elf under QEMU with one instruction per
# translation block and the execution log (-singlestep -d exec,nochain),
# keeps the program counters between its two marker calls (50 steps of the
# reference drop, settled at 20 s) and attributes them to source lines and
# files (addr2line, innermost inlined location) and to instruction kinds
# (objdump). Prints instructions per step: the total, by file, the top
# lines and the instruction mix. Deterministic: the same build gives the
# same figures.
#
#   bench/target_profile.sh [BUILD_DIR] [TOP_LINES]
#     BUILD_DIR: a cross build (default build-cortex-m4f; build-cortex-m7
#     for the M7, build-cortex-m0 for the M0), TOP_LINES: how many lines to list (default 40).
#
# Needs the cross toolchain and qemu-system-arm (toolchains/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build-cortex-m4f}
top=${2:-40}
[ -f "$dir/CMakeCache.txt" ] || { echo "no build in $dir (cmake --preset cortex-m4f)" >&2; exit 2; }
cmake --build "$dir" --target step_profile -j2 >/dev/null
elf="$dir/bench/target/step_profile.elf"
if grep -q 'cortex-m7' "$dir/CMakeCache.txt"; then
  machine="mps2-an500"; cpu="cortex-m7"
elif grep -q 'cortex-m0' "$dir/CMakeCache.txt"; then
  machine="microbit"; cpu="cortex-m0"
else
  machine="mps2-an386"; cpu="cortex-m4"
fi
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
begin=$(arm-none-eabi-nm "$elf" | awk '$3 == "chutedyn_profile_begin" { print $1 }')
end=$(arm-none-eabi-nm "$elf" | awk '$3 == "chutedyn_profile_end" { print $1 }')
steps=$(sed -n 's/^constexpr int kProfiledSteps = \([0-9]*\);/\1/p' bench/target/step_profile.cpp)
# The log goes through a FIFO: it is large (every instruction of the run),
# only the window between the markers is kept.
mkfifo "$work/log"
awk -F'[][/]' -v B="$begin" -v E="$end" '
  { pc = $3 }
  pc == B { on = 1; next }
  pc == E { on = 0 }
  on { n[pc]++ }
  END { for (p in n) print p, n[p] }' "$work/log" >"$work/pcs" &
reader=$!
qemu-system-arm -machine "$machine" -cpu "$cpu" -nographic -monitor none -serial none \
  -chardev stdio,mux=on,id=stdio0 -semihosting-config enable=on,target=native,chardev=stdio0 \
  -singlestep -d exec,nochain -D "$work/log" -kernel "$elf" </dev/null >/dev/null
wait $reader
awk '{ print "0x" $1 }' "$work/pcs" >"$work/addrs"
xargs arm-none-eabi-addr2line -e "$elf" <"$work/addrs" >"$work/lines"
arm-none-eabi-objdump -d --no-show-raw-insn "$elf" |
  awk -F'\t' '/^ +[0-9a-f]+:/ { a = $1; sub(/^ +/, "", a); sub(/:$/, "", a); print a, $2 }' \
    >"$work/ops"
paste -d' ' "$work/pcs" "$work/lines" |
  awk -v S="$steps" -v TOP="$top" -v OPS="$work/ops" '
    BEGIN {
      while ((getline l < OPS) > 0) {
        split(l, w, " "); a = w[1]; op[substr("00000000", 1, 8 - length(a)) a] = w[2]
      }
    }
    {
      pc = $1; n = $2; loc = $3; sub(/.*\//, "", loc); file = loc; sub(/:.*/, "", file)
      total += n; by_file[file] += n; by_line[loc] += n; by_op[op[pc]] += n
    }
    END {
      printf "instructions per step: %.1f (%d steps)\n\nby file:\n", total / S, S
      for (f in by_file) printf "%9.1f  %s\n", by_file[f] / S, f | "sort -rn"
      close("sort -rn")
      printf "\ntop %d lines:\n", TOP
      for (l in by_line) printf "%9.1f  %s\n", by_line[l] / S, l | ("sort -rn | head -" TOP)
      close("sort -rn | head -" TOP)
      printf "\ninstruction mix:\n"
      for (o in by_op) printf "%9.1f  %s\n", by_op[o] / S, o | "sort -rn | head -25"
    }'
