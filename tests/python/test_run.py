"""chutedyn.run: the CLI's CSV as numpy columns, and physics through it."""
import threading
import time

import numpy as np
import pytest

import chutedyn
from conftest import STILL_AIR, STEERABLE, read_csv, terminal_descent_rate


def test_run_columns_are_the_cli_csv(cli, tmp_path):
    for case, scalar, digits in ((STILL_AIR, "double", 12), (STEERABLE, "float", 9)):
        out = tmp_path / "run.csv"
        cli("run", case, "--scalar", scalar, "-o", out)
        header, rows = read_csv(out)
        r = chutedyn.run(case, scalar=scalar)
        assert r.columns == header
        assert len(r) == len(rows)
        # The CSV prints %.{digits}g: equal to that many significant digits
        # (t to 10).
        cli_values = np.array(rows)
        scale = np.maximum(np.abs(cli_values), 1e-300)
        assert np.all(np.abs(r.data - cli_values) <= 0.51 * 10.0 ** (1 - digits) * scale + 1e-300)


def test_run_columns_are_views_with_section_7_units():
    r = chutedyn.run(STILL_AIR)
    theta = r["theta"]
    assert np.shares_memory(theta, r.data)  # a view: no copy per column
    assert theta[0] == pytest.approx(30.0)  # initial.theta_deg, in deg as the CSV
    assert r.units("theta") == "deg" and r.units("p") == "deg/s" and r.units("z1") == "m"
    assert r["t"][-1] == pytest.approx(40.0) and r.steps == 4000
    with pytest.raises(KeyError, match="thetta"):
        r["thetta"]


def test_run_reaches_the_terminal_descent_rate_of_weight_over_drag():
    r = chutedyn.run(STILL_AIR)
    # 108 kg hanging under CD(0) = 0.85: the swing (0.6 deg left at 40 s)
    # changes w by well under 1e-3 m/s.
    assert r["w"][-1] == pytest.approx(terminal_descent_rate(108.0), abs=1e-3)


def test_run_step_halved_agrees_to_the_integrators_order():
    # ABM4: the error of z1 at 40 s falls about 16-fold when h halves; the
    # difference of h and h/2 bounds the error at h.
    coarse = chutedyn.run(STILL_AIR, step=0.02)["z1"][-1]
    fine = chutedyn.run(STILL_AIR, step=0.01)["z1"][-1]
    finest = chutedyn.run(STILL_AIR, step=0.005)["z1"][-1]
    assert abs(fine - finest) < abs(coarse - fine) / 8


def test_run_refuses_bad_options_by_name():
    with pytest.raises(chutedyn.CaseError, match="scalar"):
        chutedyn.run(STILL_AIR, scalar="half")
    with pytest.raises(chutedyn.CaseError, match="step"):
        chutedyn.run(STILL_AIR, step=0.0)
    with pytest.raises(chutedyn.CaseError, match="multiple of the step"):
        chutedyn.run(STILL_AIR, step=0.003)
    with pytest.raises(chutedyn.CaseError, match="no-such-case.json"):
        chutedyn.run("no-such-case.json")
    with pytest.raises(TypeError):
        chutedyn.run(42)
    for bad in (0.0, -1e-6, float("nan")):
        with pytest.raises(chutedyn.CaseError, match="adaptive"):
            chutedyn.run(STILL_AIR, adaptive=bad)


def test_run_adaptive_reaches_the_fixed_steps_descent_rate():
    # The variable-step mode (MODEL.md section 5) to 1e-8 a step: the same
    # terminal descent rate, weight over drag.
    r = chutedyn.run(STILL_AIR, adaptive=1e-8)
    assert r["t"][-1] == pytest.approx(40.0)
    assert r["w"][-1] == pytest.approx(terminal_descent_rate(108.0), abs=1e-3)


def test_run_native_timing_reports_a_time_or_the_case_error():
    import _chutedyn  # the extension's timing of the C++ runner (bench/python_overhead.py)
    seconds = _chutedyn._native_run_seconds(str(STILL_AIR), "double", 2)
    assert len(seconds) == 2 and min(seconds) > 0
    with pytest.raises(chutedyn.CaseError, match="no-such-case.json"):
        _chutedyn._native_run_seconds("no-such-case.json")


def test_run_releases_the_gil_while_the_core_flies():
    # While one thread is inside chutedyn.run, this thread keeps running
    # Python: with the GIL held it could not execute a bytecode in between.
    window = {}

    def worker():
        window["start"] = time.perf_counter()
        chutedyn.run(STILL_AIR, step=0.001)  # 40,000 steps: tens of ms
        window["end"] = time.perf_counter()

    ticks = []
    t = threading.Thread(target=worker)
    t.start()
    while t.is_alive():
        ticks.append(time.perf_counter())
    t.join()
    inside = [x for x in ticks if window["start"] < x < window["end"]]
    assert len(inside) > 100
