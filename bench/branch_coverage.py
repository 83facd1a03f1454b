#!/usr/bin/env python3
"""Branch coverage of lib/ and port/ from gcov's own JSON records.

    bench/branch_coverage.py BUILD_DIR [--source DIR] [--fail-under P]

Why not gcovr's branch figure alone: gcovr 5.2 (Debian 12) reads gcov's
text output, in which a branch that never ran carries no annotation, so
the exception edges (calls that could throw) of every copy of an inline or
template function that did not run in its translation unit count as
decisions never taken, and --exclude-throw-branches cannot drop them.
gcov's JSON intermediate format (`gcov --json-format`) marks every
exception edge, run or not; this script reads it for every .gcda under
BUILD_DIR, keeps the files under lib/ and port/ (not lib/single_include/,
as gcovr's filters in .ci/run), drops the exception edges, and merges each
line's branches over the translation units by position, as gcovr does. A
line's branch is covered when some translation unit took it.

Prints the totals and the files with the most branches not taken; exit 1
when the figure is under --fail-under (percent), 2 on a usage error.
"""
import argparse
import collections
import json
import os
import subprocess
import sys
import tempfile


def gcov_records(gcda, scratch):
    """gcov's JSON records for one .gcda (one per translation unit)."""
    folder = os.path.dirname(gcda)
    note = os.path.basename(gcda)[:-len(".gcda")] + ".gcno"
    run = subprocess.run(
        ["gcov", "--branch-probabilities", "--json-format", "--stdout", "-o", folder, note],
        capture_output=True, text=True, cwd=scratch, check=False)
    for line in run.stdout.splitlines():
        if line.startswith("{"):
            yield json.loads(line)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("build")
    ap.add_argument("--source", default=".")
    ap.add_argument("--fail-under", type=float, default=None)
    ap.add_argument("--top", type=int, default=12)
    args = ap.parse_args()
    source = os.path.realpath(args.source)
    build = os.path.realpath(args.build)
    gcdas = [os.path.join(d, f) for d, _, fs in os.walk(build) for f in fs
             if f.endswith(".gcda")]
    if not gcdas:
        print("branch_coverage: no .gcda files under " + args.build, file=sys.stderr)
        return 2
    merged = collections.defaultdict(list)  # (file, line) -> counts by position
    with tempfile.TemporaryDirectory() as scratch:
        for gcda in sorted(gcdas):
            for record in gcov_records(gcda, scratch):
                cwd = record.get("current_working_directory", "")
                for f in record["files"]:
                    path = os.path.realpath(os.path.join(cwd, f["file"]))
                    rel = os.path.relpath(path, source)
                    if not (rel.startswith("lib/") or rel.startswith("port/")):
                        continue
                    if rel.startswith("lib/single_include/"):
                        continue
                    for line in f["lines"]:
                        counts = [b["count"] for b in line["branches"] if not b["throw"]]
                        if not counts:
                            continue
                        have = merged[(rel, line["line_number"])]
                        for i, c in enumerate(counts):
                            if i < len(have):
                                have[i] += c
                            else:
                                have.append(c)
    total = sum(len(v) for v in merged.values())
    taken = sum(sum(1 for c in v if c > 0) for v in merged.values())
    if total == 0:
        print("branch_coverage: no branches in lib/ or port/", file=sys.stderr)
        return 2
    per_total, per_missed = collections.Counter(), collections.Counter()
    for (path, _), v in merged.items():
        per_total[path] += len(v)
        per_missed[path] += sum(1 for c in v if c == 0)
    percent = 100.0 * taken / total
    print(f"branches (gcov JSON, exception edges dropped): {percent:.1f}% "
          f"({taken} out of {total}) in {len(per_total)} files")
    for path, missed in per_missed.most_common(args.top):
        if missed:
            print(f"  {path}: {missed} of {per_total[path]} not taken")
    if args.fail_under is not None and percent < args.fail_under:
        print(f"branch_coverage: {percent:.1f}% is under {args.fail_under}%", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
