#!/bin/sh
# chutedyn animate's SVG of a drop, checked in the browser test's Chromium.
#   browser_svg.sh CLI CASE OUT_DIR NODE BROWSER_TEST NPM_DIR CHROMIUM
cli=$1 case_file=$2 out=$3 node=$4 script=$5 npm_dir=$6 chromium=$7
fail() { echo "FAIL: $*"; exit 1; }
mkdir -p "$out" || fail "no folder $out"
"$cli" run "$case_file" -o "$out/drop.csv" > "$out/run.log" 2>&1 || { cat "$out/run.log"; fail "run"; }
"$cli" animate "$out/drop.csv" -o "$out/drop.svg" > "$out/animate.log" 2>&1 ||
  { cat "$out/animate.log"; fail "animate"; }
exec "$node" "$script" "$npm_dir" "$chromium" "$out" svg "$out/drop.svg"
