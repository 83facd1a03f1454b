#!/usr/bin/env bash
# Python.ExampleDrawsTheDropStudy: examples/python/drop_study.py runs a
# case, a sensitivity and a Monte Carlo and writes three PNGs. One thread:
# in the coverage build two threads share gcov's atomic counters, which
# makes a run five times slower than on one.
#   python_example.sh PYTHON PYTHONPATH SCRIPT CASE SCRATCH
set -euo pipefail
python=$1 path=$2 script=$3 case=$4 scratch=$5
rm -rf "$scratch" && mkdir -p "$scratch"
out=$(PYTHONPATH=$path PYTHONDONTWRITEBYTECODE=1 MPLCONFIGDIR=$scratch/mpl \
      "$python" "$script" "$case" --runs 20 --threads 1 --out "$scratch/study")
echo "$out"
for kind in run sensitivity footprint; do
  f=$scratch/study-$kind.png
  # A PNG: its 8-byte signature, and more than a header.
  [ "$(head -c 8 "$f" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] \
    || { echo "FAIL: $f is not a PNG"; exit 1; }
  [ "$(stat -c %s "$f")" -gt 10000 ] || { echo "FAIL: $f is nearly empty"; exit 1; }
done
grep -q "^montecarlo: 20 of 20 runs" <<< "$out" || { echo "FAIL: not every run flew"; exit 1; }
# A missing case is a named error, exit 2.
set +e
PYTHONPATH=$path "$python" "$script" "$scratch/none.json" --out "$scratch/x" 2> "$scratch/err"
rc=$?
set -e
[ "$rc" -eq 2 ] && grep -q "none.json" "$scratch/err" || { echo "FAIL: a missing case gave $rc"; exit 1; }
echo PASS
