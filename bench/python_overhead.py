#!/usr/bin/env python3
"""The Python module's overhead (bench/RESULTS.md, "Python"): the time of
chutedyn.run(path) for a 40 s drop against the C++ runner's for the same
work (read the case, fly it) in the same process, interleaved, medians.

    python3 bench/python_overhead.py [--check RATIO] [--rounds N] [BUILD/python]

The import of numpy and of the module is not counted. With --check, exits 1
if the median ratio exceeds RATIO (the issue's budget: 1.05).
"""
import argparse
import pathlib
import statistics
import sys
import time


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument("module_dir", nargs="?", default="build/python")
    p.add_argument("--case", default=str(pathlib.Path(__file__).parents[1] / "examples" /
                                         "cases" / "aeroconical-still-air.json"))
    p.add_argument("--scalar", default="double")
    p.add_argument("--rounds", type=int, default=41)
    p.add_argument("--check", type=float)
    a = p.parse_args(argv)
    sys.path.insert(0, a.module_dir)
    import numpy  # noqa: F401  (not counted)
    import chutedyn
    import _chutedyn

    chutedyn.run(a.case, scalar=a.scalar)  # warm: page cache, first-touch
    _chutedyn._native_run_seconds(a.case, a.scalar, 1)
    native, python = [], []
    for _ in range(a.rounds):
        native.append(_chutedyn._native_run_seconds(a.case, a.scalar, 1)[0])
        start = time.perf_counter()
        r = chutedyn.run(a.case, scalar=a.scalar)
        python.append(time.perf_counter() - start)
        assert len(r) == 401
    n, py = statistics.median(native), statistics.median(python)
    ratio = py / n
    print(f"case {pathlib.Path(a.case).name} ({a.scalar}, 4000 steps), {a.rounds} rounds:")
    print(f"  C++ runner (load_case + run_case): median {n * 1e3:.3f} ms")
    print(f"  chutedyn.run from Python:          median {py * 1e3:.3f} ms")
    print(f"  ratio {ratio:.4f} (overhead {100 * (ratio - 1):+.2f} %)")
    if a.check is not None and ratio > a.check:
        print(f"FAIL: ratio {ratio:.4f} above the budget {a.check}")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
