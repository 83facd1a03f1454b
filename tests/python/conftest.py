"""Shared fixtures of the Python module's tests (run by ctest: Python.*).

ctest sets PYTHONPATH to the build's python/ folder, CHUTEDYN_CLI to the
command-line tool of the same build and CHUTEDYN_CASES to examples/cases.
"""
import math
import os
import pathlib
import subprocess

import pytest

CASES = pathlib.Path(os.environ.get("CHUTEDYN_CASES",
                                    pathlib.Path(__file__).parents[2] / "examples" / "cases"))
STILL_AIR = CASES / "aeroconical-still-air.json"
STEERABLE = CASES / "aeroconical-steerable.json"


@pytest.fixture
def cli():
    """Runs the CLI of the same build; returns its stdout."""
    tool = os.environ.get("CHUTEDYN_CLI")
    if not tool:
        pytest.fail("CHUTEDYN_CLI is not set (ctest sets it)")

    def run(*args):
        done = subprocess.run([tool, *map(str, args)], capture_output=True, text=True, check=True)
        return done.stdout
    return run


def read_csv(path):
    """A CSV as (header, rows of floats)."""
    lines = pathlib.Path(path).read_text().splitlines()
    return lines[0].split(","), [[float(x) for x in l.split(",")] for l in lines[1:]]


def terminal_descent_rate(mass_kg, rho=1.225, g=9.80665, diameter_m=7.32, cd0=0.85,
                          payload_cd=0.9, payload_area_m2=0.25):
    """Weight equal to the drag of canopy and payload at alpha = 0 (the
    aeroconical cases: nominal diameter 7.32 m, CD(0) = 0.85 in
    aeroconical.csv, payload CD 0.9 on 0.25 m^2)."""
    s0 = math.pi * diameter_m ** 2 / 4
    return math.sqrt(2 * mass_kg * g / (rho * (s0 * cd0 + payload_area_m2 * payload_cd)))
