#!/usr/bin/env python3
"""A drop studied from Python: one run, a sensitivity and a Monte Carlo,
drawn with matplotlib (examples/python/README.md).

    PYTHONPATH=build/python python3 examples/python/drop_study.py \
        examples/cases/aeroconical-still-air.json --runs 400 --out out/study

writes out/study-run.png, out/study-sensitivity.png and
out/study-footprint.png and prints what it drew.
"""
import argparse
import pathlib
import sys

import matplotlib
matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt
import numpy as np

import chutedyn


def draw_run(r, name, path):
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
    top.plot(r["t"], r["theta"], label="theta")
    top.plot(r["t"], r["attitude"], label="attitude")
    top.set_ylabel("deg")
    top.legend()
    bottom.plot(r["t"], r["w"], label="w")
    bottom.set_xlabel("t (s)")
    bottom.set_ylabel("m/s")
    bottom.legend()
    fig.suptitle(name)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def draw_sensitivity(se, name, path):
    # Change of the descent rate per unit relative change of each input,
    # largest first.
    base = se.base["descent_rate_m_s"][0]
    change = (se.high["descent_rate_m_s"] - se.low["descent_rate_m_s"]) / (2 * se.fraction)
    change = np.where(se.varied, change / base, 0.0)
    order = np.argsort(np.abs(change))
    fig, ax = plt.subplots(figsize=(7, 5))
    ax.barh([se.input_names[i] for i in order], change[order])
    ax.set_xlabel("relative change of the descent rate per relative change of the input")
    ax.set_title(name)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
    return se.input_names[order[-1]], change[order[-1]]


def draw_footprint(mc, name, path):
    ok = mc.ok
    x, y = mc.metrics["landing_x_m"][ok], mc.metrics["landing_y_m"][ok]
    fp = mc.footprint
    fig, ax = plt.subplots(figsize=(6, 6))
    ax.plot(y, x, ".", markersize=3, label=f"{int(ok.sum())} landings")
    a = np.linspace(0, 2 * np.pi, 181)
    for radius, label in ((fp["cep50_m"], "CEP50"), (fp["cep95_m"], "CEP95")):
        ax.plot(fp["mean_y_m"] + radius * np.sin(a), fp["mean_x_m"] + radius * np.cos(a),
                label=f"{label} {radius:.1f} m")
    ax.plot([mc.release[1]], [mc.release[0]], "k^", label="release")
    ax.set_xlabel("y1 east (m)")
    ax.set_ylabel("x1 north (m)")
    ax.set_aspect("equal", adjustable="datalim")
    ax.legend()
    ax.set_title(name)
    fig.savefig(path, dpi=100)
    plt.close(fig)


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("case")
    parser.add_argument("--runs", type=int, default=400)
    parser.add_argument("--threads", type=int, default=0, help="0: every hardware thread")
    parser.add_argument("--out", default="out/study")
    args = parser.parse_args(argv)
    try:
        case = chutedyn.Case(args.case)
    except chutedyn.CaseError as e:
        print(f"drop_study: {e}", file=sys.stderr)
        return 2
    prefix = pathlib.Path(args.out)
    prefix.parent.mkdir(parents=True, exist_ok=True)

    r = chutedyn.run(case)
    draw_run(r, case.name, f"{prefix}-run.png")
    print(f"run: {len(r)} rows, final descent rate {r['w'][-1]:.4f} m/s")

    se = chutedyn.sensitivity(case)
    top, change = draw_sensitivity(se, case.name, f"{prefix}-sensitivity.png")
    print(f"sensitivity: {len(se)} inputs, the descent rate most sensitive to {top} ({change:+.3f})")

    mc = chutedyn.montecarlo(case, runs=args.runs, threads=args.threads)
    draw_footprint(mc, case.name, f"{prefix}-footprint.png")
    fp = mc.footprint
    print(f"montecarlo: {int(mc.ok.sum())} of {len(mc)} runs, CEP50 {fp['cep50_m']:.2f} m, "
          f"CEP95 {fp['cep95_m']:.2f} m")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
