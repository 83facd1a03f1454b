#!/usr/bin/env python3
"""The time of `chutedyn identify` for a 40 s drop with 4 parameters
(bench/RESULTS.md, "Identification"; issue 23's budget: 10 s on one core).

    python3 bench/identify_time.py CLI [--check SECONDS] [--rounds N]

The drop is made by the CLI itself: the stable canopy of
aeroconical-still-air.json with 8 % more drag, 15 % less moment slope,
released at 18 deg into a 1.5 m/s side wind, recorded at 10 Hz (x1, y1, z1,
theta, phi) with Gaussian noise (0.5 m, 0.5 deg, seeded). identify starts
from the case released at 15 deg and fits table.cd_scale, table.cm_scale,
initial.theta_deg and wind.velocity.y. identify is one thread (Ceres with
one thread, the drop flown in one); the median of N rounds of wall time is
printed. With --check, exits 1 if the median exceeds SECONDS.
"""
import argparse
import csv
import json
import pathlib
import random
import statistics
import subprocess
import sys
import tempfile
import time

CASES = pathlib.Path(__file__).resolve().parents[1] / "examples" / "cases"


def main(argv):
    p = argparse.ArgumentParser()
    p.add_argument("cli")
    p.add_argument("--check", type=float)
    p.add_argument("--rounds", type=int, default=3)
    a = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as d:
        d = pathlib.Path(d)
        case = json.loads((CASES / "aeroconical-still-air.json").read_text())
        case["canopy"]["aero_table"] = str(CASES / case["canopy"]["aero_table"])
        case["integration"]["duration"] = 40.0
        case["initial"]["theta_deg"] = 15.0
        (d / "start.json").write_text(json.dumps(case))
        truth = json.loads(json.dumps(case))
        rows = list(csv.reader(open(CASES / "aeroconical.csv")))
        with open(d / "truth-table.csv", "w") as f:
            f.write(",".join(rows[0]) + "\n")
            for r in rows[1:]:
                f.write(f"{r[0]},{r[1]},{float(r[2]) * 1.08!r},{float(r[3]) * 0.85!r}\n")
        truth["canopy"]["aero_table"] = str(d / "truth-table.csv")
        truth["initial"]["theta_deg"] = 18.0
        truth["wind"] = {"type": "steady", "velocity": [0.0, 1.5, 0.0]}
        (d / "truth.json").write_text(json.dumps(truth))
        subprocess.run([a.cli, "run", str(d / "truth.json"), "-o", str(d / "truth.csv")],
                       check=True, stdout=subprocess.DEVNULL)
        g = random.Random(1)
        with open(d / "truth.csv") as f, open(d / "drop.csv", "w") as out:
            r = csv.DictReader(f)
            out.write("t,x1,y1,z1,theta,phi\n")
            for row in list(r)[1:]:
                out.write(",".join([row["t"]] + [
                    f"{float(row[k]) + g.gauss(0, 0.5):.6f}"
                    for k in ("x1", "y1", "z1", "theta", "phi")]) + "\n")
        command = [a.cli, "identify", str(d / "start.json"), str(d / "drop.csv"), "--fit",
                   "table.cd_scale,table.cm_scale,initial.theta_deg,wind.velocity.y",
                   "--sigma", "x1=0.5,y1=0.5,z1=0.5,theta=0.5,phi=0.5",
                   "-o", str(d / "fit.json")]
        times = []
        for _ in range(a.rounds):
            t0 = time.perf_counter()
            subprocess.run(command, check=True, stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
            times.append(time.perf_counter() - t0)
        fit = json.loads((d / "fit.json").read_text())
    median = statistics.median(times)
    estimates = ", ".join(f"{k} {v['estimate']:.4g} +- {v.get('standard_error', float('nan')):.2g}"
                          for k, v in fit["parameters"].items())
    print(f"identify, a 40 s drop with 4 parameters ({fit['measurements']} values, "
          f"{fit['iterations']} iterations, converged {fit['converged']}): median {median:.2f} s "
          f"of {len(times)} rounds ({', '.join(f'{t:.2f}' for t in times)}); {estimates}")
    if a.check is not None and median > a.check:
        print(f"over the budget of {a.check} s")
        return 1
    if not fit["converged"]:
        print("the fit did not converge")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
