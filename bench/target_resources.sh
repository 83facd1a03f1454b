#!/usr/bin/env bash
# Resource report of the core on the Cortex-M targets, per target and scalar
# (and a landing prediction and a steered step, bench/target/predict_costs.cpp):
#   - flash and RAM of the core's object (examples/firmware/core_object.cpp:
#     the simulator as the firmware uses it, with the sensor adapter), and of
#     the whole example firmware (arm-none-eabi-size);
#   - sizeof the simulator object: the firmware's (with the sensor adapter)
#     and the default Simulator<S> (step_costs.elf's, still air, table);
#   - the stack of one step(): the worst static call path from GCC's
#     -fcallgraph-info=su (frames of the core's own functions; the C
#     library's sinf/atan2f/... are external and not in it), and the depth
#     measured on the emulated target by stack painting (everything);
#   - instructions per step: QEMU with -icount shift=0 (every instruction
#     takes 1 ns of virtual time), SysTick counting the 25 MHz processor
#     clock around each step() of the 40 s reference drop, calibrated by a
#     loop of known length (200000 instructions), averaged over the 4000
#     steps; min and max are single steps (resolution 40 instructions).
#
#   bench/target_resources.sh            all five combinations, writes bench/TARGETS.md
#   bench/target_resources.sh --check    only the presets' builds (build-cortex-m4f float,
#                                        build-cortex-m7 double, build-cortex-m0 float);
#                                        fails if a budget is exceeded
#
# Needs gcc-arm-none-eabi, picolibc-arm-none-eabi, libstdc++-arm-none-eabi-picolibc and
# qemu-system-arm (toolchains/README.md).
set -euo pipefail
cd "$(dirname "$0")/.."

check=0
[ "${1:-}" = "--check" ] && check=1

# Stack budgets of one step (painted, bytes): the Cortex-M4F float build's
# is the architecture's budget (512); the others about 1.25 times what was
# measured when they were set (M4F double 1000, M7 float 432, M7 double
# 848, M0 568).
budget_stack() {
  case "$1-$2" in
    cortex-m4f-float) echo 512 ;;
    cortex-m4f-double) echo 1250 ;;
    cortex-m7-float) echo 540 ;;
    cortex-m7-double) echo 1060 ;;
    cortex-m0-float) echo 710 ;;
  esac
}
# Flash of the core's object (text + data, bytes): the Cortex-M4F float
# build's budget; the others are reported.
budget_core_flash() {
  case "$1-$2" in
    cortex-m4f-float) echo 24576 ;;
    *) echo "" ;;
  esac
}
# Instructions of a landing prediction of 60 s of descent
# (bench/target/predict_costs.cpp): the Cortex-M4F float build's budget
# (about 12 ms at 168 MHz, issue 19); the others are reported.
budget_predict() {
  case "$1-$2" in
    cortex-m4f-float) echo 2000000 ;;
    *) echo "" ;;
  esac
}
# sizeof(Simulator<float>), the default still-air simulator with the table
# as the README builds it (bench/target/step_costs.cpp's): the Cortex-M4F
# float build's budget; the others are reported.
budget_sizeof() {
  case "$1-$2" in
    cortex-m4f-float) echo 1024 ;;
    *) echo "" ;;
  esac
}
# Instructions of a still-air step (step_costs.elf's mean): the
# architecture's budgets for the Cortex-M4F float, Cortex-M7 double and
# Cortex-M0 float builds, each "enforced" (a mean over it fails the script)
# or "reported" (shown beside the mean; a budget not yet met, see
# bench/RESULTS.md for where the step goes and what was tried). A reported
# budget that is met is printed as such: make it enforced here.
budget_step_instructions() {
  case "$1-$2" in
    cortex-m4f-float) echo "1300 reported" ;;
    cortex-m7-double) echo "1450 reported" ;;
    cortex-m0-float) echo "30000 reported" ;;
    *) echo "" ;;
  esac
}
# RAM of the whole firmware (data + bss, the stack region included):
# the Cortex-M0's 16 KiB part.
budget_firmware_ram() {
  case "$1" in
    cortex-m0) echo 16384 ;;
    *) echo "" ;;
  esac
}

# The step budgets of the combinations in $combos as the header text says
# them: "Cortex-M4F float 1300, reported; ...".
step_budgets_text() {
  local text="" combo target scalar dir budget mode name
  for combo in $combos; do
    IFS=: read -r target scalar dir <<<"$combo"
    read -r budget mode <<<"$(budget_step_instructions "$target" "$scalar")"
    [ -n "$budget" ] || continue
    name=$(sed 's/^cortex-m/Cortex-M/; s/f$/F/' <<<"$target")
    text+="${text:+; }$name $scalar $budget, $mode"
  done
  echo "$text"
}

machine_of() {
  case "$1" in
    cortex-m4f) echo "mps2-an386 cortex-m4" ;;
    cortex-m7) echo "mps2-an500 cortex-m7" ;;
    cortex-m0) echo "microbit cortex-m0" ;;
  esac
}

if [ $check = 1 ]; then
  combos="cortex-m4f:float:build-cortex-m4f cortex-m7:double:build-cortex-m7 cortex-m0:float:build-cortex-m0"
else
  combos="cortex-m4f:float:build-resources/cortex-m4f-float cortex-m4f:double:build-resources/cortex-m4f-double cortex-m7:float:build-resources/cortex-m7-float cortex-m7:double:build-resources/cortex-m7-double cortex-m0:float:build-resources/cortex-m0-float"
fi

rows=""
costs_rows=""
grid_rows=""
steer_rows=""
failed=0
for combo in $combos; do
  IFS=: read -r target scalar dir <<<"$combo"
  # A toolchain file's flags reach a build folder only when it is first
  # configured: one configured before its toolchain file changed would
  # report the old flags' figures.
  if [ -f "$dir/CMakeCache.txt" ] && { [ "toolchains/$target.cmake" -nt "$dir/CMakeCache.txt" ] ||
    [ toolchains/cortex-m-common.cmake -nt "$dir/CMakeCache.txt" ]; }; then
    if [ $check = 1 ]; then
      echo "$dir was configured before its toolchain file changed: configure it again (rm -rf $dir; cmake --preset $target ...)" >&2
      exit 2
    fi
    rm -rf "$dir"
  fi
  if [ ! -f "$dir/CMakeCache.txt" ]; then
    cmake -S . -B "$dir" --toolchain "toolchains/$target.cmake" -DCHUTEDYN_SCALAR="$scalar" \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCHUTEDYN_WERROR=ON >/dev/null
  else
    cmake "$dir" >/dev/null  # picks up targets added since it was configured
  fi
  cmake --build "$dir" -j2 --target drop_firmware chutedyn_core_object step_costs predict_costs >/dev/null
  elf="$dir/examples/firmware/drop_firmware.elf"
  obj=$(find "$dir/examples/firmware/CMakeFiles/chutedyn_core_object.dir" -name 'core_object.cpp.obj')
  ci=$(find "$dir/examples/firmware/CMakeFiles/chutedyn_core_object.dir" -name 'core_object.cpp.ci')
  read -r core_text core_data core_bss _ < <(arm-none-eabi-size "$obj" | tail -n 1)
  read -r fw_text fw_data fw_bss _ < <(arm-none-eabi-size "$elf" | tail -n 1)
  read -r static_stack dynamic externals < <(awk -v ROOT=chutedyn_core_step -f bench/worst_stack.awk "$ci")
  # shellcheck disable=SC2046
  report=$(QEMU_ICOUNT=1 toolchains/qemu-run $(machine_of "$target") "$elf" | grep '^#')
  sizeof=$(sed -n 's/.*sizeof(Simulator) \([0-9]*\) bytes/\1/p' <<<"$report")
  read -r mean tmin tmax < <(sed -n 's/# SysTick ticks per step: mean \([0-9.]*\), min \([0-9]*\), max \([0-9]*\)/\1 \2 \3/p' <<<"$report")
  painted=$(sed -n 's/# stack of one step (painted): \([0-9]*\) bytes/\1/p' <<<"$report")
  read -r cal_instr cal_ticks < <(sed -n 's/# calibration: \([0-9]*\) instructions in \([0-9]*\) ticks/\1 \2/p' <<<"$report")
  per_tick=$(awk -v i="$cal_instr" -v t="$cal_ticks" 'BEGIN { printf "%.3f", i / t }')
  instr_mean=$(awk -v m="$mean" -v k="$per_tick" 'BEGIN { printf "%.0f", m * k }')
  instr_min=$(awk -v m="$tmin" -v k="$per_tick" 'BEGIN { printf "%.0f", m * k }')
  instr_max=$(awk -v m="$tmax" -v k="$per_tick" 'BEGIN { printf "%.0f", m * k }')
  budget=$(budget_stack "$target" "$scalar")
  verdict="ok"
  if [ "$painted" -gt "$budget" ]; then verdict="OVER BUDGET"; failed=1; fi
  flash_budget=$(budget_core_flash "$target" "$scalar")
  if [ -n "$flash_budget" ] && [ $((core_text + core_data)) -gt "$flash_budget" ]; then
    verdict="CORE FLASH OVER BUDGET ($flash_budget)"; failed=1
  fi
  # The whole firmware's RAM on a part that has little: data, bss and the stack region.
  ram_budget=$(budget_firmware_ram "$target")
  if [ -n "$ram_budget" ] && [ "$fw_data" -gt 0 ] && [ $((fw_data + fw_bss)) -gt "$ram_budget" ]; then
    verdict="FIRMWARE RAM OVER BUDGET ($ram_budget)"; failed=1
  fi
  if ! cmake -DNM=arm-none-eabi-nm -DELF="$elf" -P examples/firmware/check_firmware_symbols.cmake >/dev/null 2>&1; then
    verdict="HEAP OR EXCEPTION SYMBOLS"; failed=1
  fi
  printf '%s %s: core object text %s data %s bss %s; firmware text %s data %s bss %s; sizeof(Simulator) %s;\n  stack of step(): static %s B (+ external: %s), painted %s B (budget %s): %s;\n  instructions per step: mean %s, min %s, max %s (%s instructions per tick)\n' \
    "$target" "$scalar" "$core_text" "$core_data" "$core_bss" "$fw_text" "$fw_data" "$fw_bss" "$sizeof" \
    "$static_stack" "${externals:-none}" "$painted" "$budget" "$verdict" "$instr_mean" "$instr_min" "$instr_max" "$per_tick"
  rows+="| $target | $scalar | $core_text | $((core_data + core_bss)) | $fw_text | $((fw_data + fw_bss)) | $sizeof | $static_stack | $painted ($budget) | $instr_mean | $instr_min / $instr_max |"$'\n'
  # Every step of the still-air drop to 2.5 instructions (bench/target/step_costs.cpp).
  # shellcheck disable=SC2046
  costs=$(QEMU_ICOUNT=1 toolchains/qemu-run $(machine_of "$target") "$dir/bench/target/step_costs.elf" | grep '^# ')
  val() { sed -n "s/^# $1: \([0-9.]*\).*/\1/p" <<<"$costs"; }
  default_sizeof=$(val 'sizeof default simulator')
  sizeof_budget=$(budget_sizeof "$target" "$scalar")
  sizeof_cell=$default_sizeof
  if [ -n "$sizeof_budget" ]; then
    sizeof_cell="$default_sizeof ($sizeof_budget)"
    if [ -z "$default_sizeof" ] || [ "$default_sizeof" -gt "$sizeof_budget" ]; then
      echo "  sizeof(Simulator<S>) ${default_sizeof:-unknown} OVER BUDGET ($sizeof_budget)"; failed=1
    fi
  fi
  printf '  sizeof(Simulator<S>) (default, still air, table): %s\n' "$sizeof_cell"
  read -r step_budget step_mode <<<"$(budget_step_instructions "$target" "$scalar")"
  step_mean=$(val 'step mean')
  step_cell=$step_mean
  if [ -n "$step_budget" ]; then
    step_met=$(awk -v m="$step_mean" -v b="$step_budget" 'BEGIN { print (m != "" && m + 0 <= b + 0) ? "met" : "not met" }')
    if [ "$step_mode" = enforced ]; then
      step_cell="$step_mean ($step_budget)"
      if [ "$step_met" != "met" ]; then
        echo "  still-air step ${step_mean:-failed} instructions OVER BUDGET ($step_budget)"; failed=1
      fi
    else
      step_cell="$step_mean ($step_budget, $step_met)"
      if [ "$step_met" = "met" ]; then
        echo "  still-air step $step_mean instructions: the budget of $step_budget is met; make it enforced in budget_step_instructions"
      else
        echo "  still-air step ${step_mean:-failed} instructions: over the budget of $step_budget (reported, not enforced)"
      fi
    fi
  fi
  printf '  still-air step (step_costs.elf): mean %s, steady min %s, max %s, max/min %s; first (RK4) step %s; right-hand side %s; sin %s, cos %s, atan2 %s, trig::incidence %s, trig::sincos %s; 3-D drop steady min %s, max %s\n' \
    "$(val 'step mean')" "$(val 'steady step min')" "$(val 'steady step max')" "$(val 'both drops steady max\/min')" \
    "$(val 'step max')" "$(val 'op right-hand side')" "$(val 'op sin')" "$(val 'op cos')" "$(val 'op atan2')" "$(val 'op trig::incidence')" \
    "$(val 'op trig::sincos')" "$(val '3-D steady step min')" "$(val '3-D steady step max')"
  printf '  two-angle grid: lookup %s to %s over four kinds of query; 3-D drop step mean %s, steady min %s, max %s\n' \
    "$(val 'op grid lookup min')" "$(val 'op grid lookup max')" "$(val 'grid 3-D step mean')" \
    "$(val 'grid 3-D steady step min')" "$(val 'grid 3-D steady step max')"
  if [ -n "$(val 'grid 3-D step mean')" ]; then
    grid_rows+="| $target | $scalar | $(val 'op grid lookup min') / $(val 'op grid lookup max') | $(val 'op table lookup') | $(val 'grid 3-D step mean') | $(val 'grid 3-D steady step min') / $(val 'grid 3-D steady step max') | $(val '3-D step mean') |"$'\n'
  fi
  # A landing prediction and a steered step (bench/target/predict_costs.cpp).
  # shellcheck disable=SC2046
  steer=$(QEMU_ICOUNT=1 toolchains/qemu-run $(machine_of "$target") "$dir/bench/target/predict_costs.elf" | grep '^# ')
  sval() { sed -n "s/^# $1: \([0-9.]*\).*/\1/p" <<<"$steer"; }
  predict=$(sval 'predict 60 s')
  predict_budget=$(budget_predict "$target" "$scalar")
  predict_cell=$predict
  if [ -n "$predict_budget" ]; then
    predict_cell="$predict ($predict_budget)"
    if [ -z "$predict" ] || [ "$predict" -gt "$predict_budget" ]; then
      echo "  landing prediction ${predict:-failed} OVER BUDGET ($predict_budget)"; failed=1
    fi
  fi
  printf '  landing prediction of 60 s (predict_costs.elf): %s instructions, %s; steered step mean %s; sizeof steerable simulator %s\n' \
    "$predict_cell" "$(sed -n 's/^# predict steps: //p' <<<"$steer")" "$(sval 'steered step mean')" \
    "$(sval 'sizeof steerable simulator')"
  steer_rows+="| $target | $scalar | $predict_cell | $(sed -n 's/^# predict steps: \([0-9]*\),.*/\1/p' <<<"$steer") | $(sval 'steered step mean') | $(val 'step mean') | $(sval 'sizeof steerable simulator') |"$'\n'
  costs_rows+="| $target | $scalar | $sizeof_cell | $step_cell | $(val 'steady step min') / $(val 'steady step max') | $(val '3-D steady step min') / $(val '3-D steady step max') | $(val 'both drops steady max\/min') | $(val 'step max') | $(val 'op right-hand side') | $(val 'op sin') / $(val 'op cos') / $(val 'op atan2') | $(val 'op trig::incidence') / $(val 'op trig::sincos') |"$'\n'
done

if [ $check = 0 ]; then
  {
    echo "# Resources on the Cortex-M targets"
    echo
    echo "Generated by \`bench/target_resources.sh\` ($(date -u +%Y-%m-%d), $(arm-none-eabi-gcc --version | head -n 1), $(qemu-system-arm --version | head -n 1)); the method of each column is at the top of the script."
    echo "Core: the simulator with the sensor adapter as the firmware uses it (\`examples/firmware/core_object.cpp\`). Firmware: \`drop_firmware.elf\` with picolibc's printf, libm and start-up. Sizes in bytes; RAM = data + bss (the firmware's simulator is a static object; the firmware's bss includes picolibc's 2 KiB stack region). Budgets CI enforces: the painted stack (each row), the Cortex-M4F float core's flash ($(budget_core_flash cortex-m4f float)), the Cortex-M0 firmware's RAM ($(budget_firmware_ram cortex-m0), its part's), and the default \`Simulator<float>\`'s size on the Cortex-M4F ($(budget_sizeof cortex-m4f float), the second table). The instructions of a still-air step have budgets too ($(step_budgets_text), the second table): an enforced one fails CI when the mean is over it; a reported one, not yet met, is shown beside the mean with whether it is met (bench/RESULTS.md: where the step goes, what was tried). sizeof(Simulator) here is the firmware's, with the sensor adapter."
    echo "Stack of one step: static = the worst call path of the core's own frames (-fcallgraph-info=su), without the C library's sinf/cosf/atan2f/sqrtf; painted = measured on the target, everything included, the deeper of the first step (RK4 start-up) and one in mid-run (Adams), and the budget CI enforces. Instructions per step: QEMU -icount shift=0, SysTick around each of the 4000 steps of the 40 s reference drop, calibrated on a 200000-instruction loop; mean over the run, min/max of single steps (40-instruction resolution; max is an RK4 start-up step)."
    echo
    echo "| target | scalar | core flash | core RAM | firmware flash | firmware RAM | sizeof(Simulator) | stack static | stack painted (budget) | instructions/step | min / max |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    printf '%s' "$rows"
    echo
    echo "Per step, to 2.5 instructions: \`bench/target/step_costs.elf\` flies the same case in still air with \`Simulator<S>\` (no sensor adapter: the default simulator as the README builds it, whose size CI holds to 1024 bytes on the Cortex-M4F) and, before each of the 4000 steps, lets 16 copies of the simulator take that step inside one SysTick window (one copy on the Cortex-M0, whose 16 KiB hold no more: a step of tens of thousands of instructions needs no finer resolution than the tick's 62.5; the two-angle grid's figures are left out there for the same reason); then the same drop started in 3-D (phi 0.2 rad, psi 0.5 rad, p 0.1 rad/s, r 0.3 rad/s; the reference drop stays in one plane). Steady = every step but the three RK4 start-up steps (the first is the most expensive step of the run); max/min over the steady steps of both drops. Operations: 1000 calls each on varying arguments, net of the loop; sin / cos / atan2 are the C library's, trig:: the core's."
    echo
    echo "| target | scalar | sizeof(Simulator<S>) (budget) | still-air step, mean (budget) | steady min / max | 3-D drop steady min / max | steady max/min (both) | first step (RK4) | right-hand side | C library sin / cos / atan2 | trig::incidence / trig::sincos |"
    echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
    printf '%s' "$costs_rows"
    echo
    echo "The two-angle aerodynamic grid (lib/docs/plane_symmetry.md): the reference table sampled every 15 deg of azimuth. Lookup: 1000 varying queries of each of four kinds (small incidence and azimuth; mid incidence, azimuth past 90 deg; incidence beyond the table, mirrored; a negative azimuth), net of computing the query; min / max over the four kinds. Step: the 3-D drop above flown with the grid in place of the table."
    echo
    echo "| target | scalar | grid lookup min / max over the query kinds | table lookup | 3-D drop step with the grid, mean | steady min / max | 3-D drop step with the table, mean |"
    echo "| --- | --- | --- | --- | --- | --- | --- |"
    printf '%s' "$grid_rows"
    echo
    echo "Steering (lib/docs/control.md), \`bench/target/predict_costs.elf\` on the shipped steerable case (examples/cases/aeroconical-steerable.json, its three channels): a landing prediction of 60 s of descent (predict_landing with a scratch simulator at 0.1 s, from the flight's state at 20 s to the ground 402 m below, slip_x planned at +1; one call in one SysTick window; the budget CI enforces on the Cortex-M4F, about 12 ms at 168 MHz), and the steered step (\`Steerable<PaperModel, 4>\`, slip_x at +1 and slip_y at -0.5 from the start, 4000 steps in one window), beside the plain still-air step of the table above."
    echo
    echo "| target | scalar | prediction of 60 s, instructions (budget) | scratch steps | steered step, mean | plain step, mean | sizeof(steerable Simulator) |"
    echo "| --- | --- | --- | --- | --- | --- | --- |"
    printf '%s' "$steer_rows"
  } > bench/TARGETS.md
  echo "wrote bench/TARGETS.md"
fi
exit $failed
