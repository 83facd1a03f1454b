#!/bin/bash
# Runs every benchmark and regenerates the measured tables of
# bench/RESULTS.md (the blocks between <!-- generated:NAME:begin/end -->
# markers; the prose around them is kept) and bench/TARGETS.md.
#
#   bench/run_all.sh [BUILD_DIR]        (default: build)
#
# Needs a host build with the benchmarks (CHUTEDYN_BUILD_BENCH, Catch2,
# Boost), valgrind, and the Cortex-M toolchain and QEMU for the targets
# (bench/target_resources.sh). Takes about 5 minutes. Raw outputs are kept
# in BUILD_DIR/bench/results/.
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
raw="$build/bench/results"
mkdir -p "$raw"
cmake --build "$build" -j2 --target chutedyn_bench chutedyn_step_count chutedyn_step_count_steered >/dev/null
bench="$build/bench/chutedyn_bench"

echo "ratios against odeint ..."
"$bench" "[ratios]" >"$raw/ratios.txt"
echo "jitter ..."
"$bench" "[jitter]" >"$raw/jitter.txt"
echo "two cores ..."
"$bench" "[cores]" >"$raw/cores.txt"
echo "callgrind instruction counts ..."
bench/callgrind_counts.sh "$build" >"$raw/callgrind.md"
echo "targets (QEMU) ..."
bench/target_resources.sh >"$raw/targets.txt"

# --- tables from the raw outputs -------------------------------------------
# ratios.txt: per scalar a block "float, median of ..." with method rows and a
# closing "chutedyn step / right-hand side: R;  chutedyn / odeint ABM4: Q".
ratios_table=$(awk '
  /^float, median/ { s = "float" } /^double, median/ { s = "double" }
  /^  (chutedyn step|odeint|plain RK4|right-hand side)/ && !/right-hand side:/ {
    line = $0; sub(/^  /, "", line)
    name = substr(line, 1, 36); sub(/ +$/, "", name)
    n = split(substr(line, 37), f, " ")
    if (!(name in seen)) { seen[name] = 1; order[++k] = name; rhs[name] = f[2] }
    ns[name, s] = f[1]; vs[name, s] = f[3]
  }
  END {
    print "| method | float ns/step | double ns/step | RHS per step | float vs chutedyn | double vs chutedyn |"
    print "| --- | --- | --- | --- | --- | --- |"
    for (i = 1; i <= k; ++i) { m = order[i]
      printf "| %s | %s | %s | %s | %s | %s |\n", m, ns[m, "float"], ns[m, "double"], rhs[m], vs[m, "float"], vs[m, "double"] }
  }' "$raw/ratios.txt")
read -r f_rhs f_ode d_rhs d_ode < <(awk '
  /chutedyn step \/ right-hand side/ { gsub(/;/, ""); r[++n] = $6; o[n] = $11 }
  END { print r[1], o[1], r[2], o[2] }' "$raw/ratios.txt")
read -r f_chain d_chain < <(awk '
  /chutedyn step \/ chained right-hand side/ { c[++n] = $NF }
  END { print c[1], c[2] }' "$raw/ratios.txt")

# jitter.txt: "float, ..." / "double, ..." then rows "  LABEL min A median B p99 C p99.9 D max E ns ..."
jitter_table=$(awk '
  /^float,/ { s = "float" } /^double,/ { s = "double" }
  /^  (typical|worst|clock alone)/ {
    label = $0; sub(/^  /, "", label); sub(/ +min .*/, "", label)
    for (i = 1; i <= NF; ++i) {
      if ($i == "min") mn = $(i + 1); if ($i == "median") md = $(i + 1); if ($i == "p99") p99 = $(i + 1)
      if ($i == "p99.9") p999 = $(i + 1); if ($i == "max") mx = $(i + 1)
    }
    printf "| %s | %s | %s | %s | %s | %s | %s | %.2f | %.0f |\n", s, label, mn, md, p99, p999, mx, p999 / md, mx / md
  }
  BEGIN {
    print "| scalar | case | min | median | p99 | p99.9 | max | p99.9 / median | max / median |"
    print "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
  }' "$raw/jitter.txt")
read -r f_worst d_worst < <(awk '
  /^float,/ { s = 1 } /^double,/ { s = 2 }
  /^  worst/ { for (i = 1; i <= NF; ++i) { if ($i == "median") md = $(i + 1); if ($i == "p99.9") p = $(i + 1) }
               w[s] = sprintf("%.2f", p / md) }
  END { print w[1], w[2] }' "$raw/jitter.txt")

# cores.txt
cores_table=$(awk '
  /^float,/ { s = "float" } /^double,/ { s = "double" }
  /^  (one simulator|two at once)/ {
    label = $0; sub(/^  /, "", label); sub(/ +median .*/, "", label)
    for (i = 1; i <= NF; ++i) { if ($i == "median" && md == "") md = $(i + 1); if ($i == "p99.9") p = $(i + 1) }
    match($0, /median vs alone [0-9.]+/); va = substr($0, RSTART + 16, RLENGTH - 16)
    printf "| %s | %s | %s | %s | %s | %.2f |\n", s, label, md, p, va, p / md; md = ""
  }
  BEGIN {
    print "| scalar | run | median ns/step | p99.9 | median vs alone | p99.9 / median |"
    print "| --- | --- | --- | --- | --- | --- |"
  }' "$raw/cores.txt")
batch_table=$(awk '
  /^float,/ { s = "float" } /^double,/ { s = "double" }
  /batch of/ {
    match($0, /batch of [0-9]+/); n = substr($0, RSTART + 9, RLENGTH - 9)
    match($0, /1 thread [0-9.]+ s \([0-9]+/); split(substr($0, RSTART, RLENGTH), a, " "); t1 = a[3]; r1 = substr(a[5], 2)
    match($0, /2 threads [0-9.]+ s \([0-9]+/); split(substr($0, RSTART, RLENGTH), b, " "); t2 = b[3]; r2 = substr(b[5], 2)
    match($0, /scaling [0-9.]+/); sc = substr($0, RSTART + 8, RLENGTH - 8)
    match($0, /identical: [A-Za-z]+/); id = substr($0, RSTART + 11, RLENGTH - 11)
    printf "| %s | %s | %s s (%s drops/s) | %s s (%s drops/s) | %s | %s |\n", s, n, t1, r1, t2, r2, sc, id
  }
  BEGIN {
    print "| scalar | drops | 1 thread | 2 threads | scaling | results identical |"
    print "| --- | --- | --- | --- | --- | --- |"
  }' "$raw/cores.txt")

callgrind_table=$(cat "$raw/callgrind.md")

# targets.txt: "cortex-m4f float: ..." then "  still-air step (step_costs.elf): mean M, steady min A, max B, max/min R; first (RK4) step F; ..."
targets_line() {  # target scalar -> "mean min max ratio first"
  awk -v want="$1 $2:" '
    index($0, want) == 1 { on = 1; next }
    on && /still-air step/ {
      gsub(/[,;]/, ""); for (i = 1; i <= NF; ++i) {
        if ($i == "mean") m = $(i + 1); if ($i == "min" && lo == "") lo = $(i + 1); if ($i == "max" && hi == "") hi = $(i + 1)
        if ($i == "max/min") r = $(i + 1); if ($i == "step" && $(i - 1) == "(RK4)") f = $(i + 1) }
      print m, lo, hi, r, f; exit }' "$raw/targets.txt"
}
read -r m4_mean m4_lo m4_hi m4_r m4_first < <(targets_line cortex-m4f float)
read -r m7_mean m7_lo m7_hi m7_r m7_first < <(targets_line cortex-m7 double)
yes_no() { awk -v a="$1" -v b="$2" -v op="$3" 'BEGIN { ok = (op == "le") ? (a + 0 <= b + 0) : (a + 0 < b + 0); print ok ? "yes" : "no" }'; }
summary_table=$(cat <<EOF
| figure | float | double | target | reached |
| --- | --- | --- | --- | --- |
| host: step / right-hand side, independent calls | $f_rhs | $d_rhs | <= 2.3 | float $(yes_no "$f_rhs" 2.3 le), double $(yes_no "$d_rhs" 2.3 le) |
| host: step / right-hand side, chained calls (as inside a step) | $f_chain | $d_chain | <= 2.3 | float $(yes_no "$f_chain" 2.3 le), double $(yes_no "$d_chain" 2.3 le) |
| host: step / odeint ABM4 | $f_ode | $d_ode | <= 0.9 | float $(yes_no "$f_ode" 0.9 le), double $(yes_no "$d_ode" 0.9 le) |
| host: p99.9 / median step time, worst case | $f_worst | $d_worst | < 2 | float $(yes_no "$f_worst" 2 lt), double $(yes_no "$d_worst" 2 lt) |
| host: heap allocations | 0 | 0 | 0 | yes (\`chutedyn_alloc_tests\`, a test) |
| Cortex-M4F float: instructions per step (still air, mean) | $m4_mean | | <= 1500 | $(yes_no "$m4_mean" 1500 le) |
| Cortex-M7 double: instructions per step (still air, mean) | | $m7_mean | <= 1700 | $(yes_no "$m7_mean" 1700 le) |
| targets: most / least expensive steady step (planar and 3-D drop) | $m4_r (M4F) | $m7_r (M7) | <= 1.05 | M4F $(yes_no "$m4_r" 1.05 le), M7 $(yes_no "$m7_r" 1.05 le) (RK4 start-up steps excepted: first step $m4_first / $m7_first) |
EOF
)

# --- splice into RESULTS.md --------------------------------------------------
replace_block() {  # name content
  local name=$1 content=$2 file=bench/RESULTS.md tmp
  grep -q "<!-- generated:$name:begin -->" "$file" || { echo "RESULTS.md: no block $name" >&2; exit 1; }
  tmp=$(mktemp)
  awk -v name="$name" -v content="$content" '
    $0 == "<!-- generated:" name ":begin -->" { print; print content; skip = 1; next }
    $0 == "<!-- generated:" name ":end -->" { skip = 0 }
    !skip { print }' "$file" >"$tmp"
  mv "$tmp" "$file"
}
replace_block summary "$summary_table"
replace_block ratios "$ratios_table"
replace_block jitter "$jitter_table"
replace_block cores "$cores_table"
replace_block batch "$batch_table"
replace_block callgrind "$callgrind_table"
replace_block machine "Measured $(date -u +%Y-%m-%d) on $(uname -m), $(nproc) CPUs, $(gcc --version | head -n 1), by \`bench/run_all.sh\`."
echo "wrote bench/RESULTS.md and bench/TARGETS.md (raw outputs in $raw)"
