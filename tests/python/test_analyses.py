"""chutedyn.montecarlo, chutedyn.sensitivity and chutedyn.modes against the CLI and physics."""
import math

import numpy as np
import pytest

import chutedyn
from conftest import STILL_AIR, CASES, read_csv, terminal_descent_rate


def test_montecarlo_arrays_are_the_cli_csv(cli, tmp_path):
    out = tmp_path / "mc.csv"
    cli("montecarlo", STILL_AIR, "--runs", 24, "--seed", 7, "--duration", 30, "-o", out)
    header, rows = read_csv(out)
    mc = chutedyn.montecarlo(STILL_AIR, runs=24, seed=7, duration=30, threads=2)
    assert len(mc) == 24 and mc.ok.all()
    table = np.array(rows)
    names = header[2:2 + len(mc.input_names)]
    assert names == mc.input_names
    # The CSV prints 10 significant digits.
    assert np.allclose(mc.inputs, table[:, 2:2 + len(names)], rtol=1e-9, atol=0)
    for metric in ("descent_rate_m_s", "amplitude_deg", "period_s", "drift_m", "landing_x_m"):
        assert np.allclose(mc.metrics[metric], table[:, header.index(metric)], rtol=1e-9,
                           atol=1e-12)


def test_montecarlo_is_the_same_on_any_number_of_threads():
    one = chutedyn.montecarlo(STILL_AIR, runs=12, seed=3, duration=20, threads=1)
    two = chutedyn.montecarlo(STILL_AIR, runs=12, seed=3, duration=20, threads=2)
    assert np.array_equal(one.inputs, two.inputs)
    assert np.array_equal(one.metrics["landing_x_m"], two.metrics["landing_x_m"])
    assert one.footprint == two.footprint


def test_montecarlo_without_dispersion_is_the_drop_itself():
    mc = chutedyn.montecarlo(STILL_AIR, runs=4, sigma=0.0, sigma_theta_deg=0.0, duration=40)
    rate = mc.metrics["descent_rate_m_s"]
    assert np.all(rate == rate[0])
    assert rate[0] == pytest.approx(terminal_descent_rate(108.0), rel=1e-3)
    fp = mc.footprint
    assert fp["count"] == 4 and fp["cep95_m"] == pytest.approx(0.0, abs=1e-9)


def test_montecarlo_refuses_bad_options_by_name():
    with pytest.raises(chutedyn.CaseError, match="--runs"):
        chutedyn.montecarlo(STILL_AIR, runs=0)
    with pytest.raises(chutedyn.CaseError, match="--sigma"):
        chutedyn.montecarlo(STILL_AIR, runs=2, sigma=0.5)
    with pytest.raises(chutedyn.CaseError, match="threads"):
        chutedyn.montecarlo(STILL_AIR, runs=2, threads=-1)


def test_sensitivity_rows_are_the_cli_csv(cli, tmp_path):
    # 20 s of the drop (the window, 10 to 20 s, is past the first swing),
    # written to a file the CLI reads: the Case's text, its table by
    # absolute path.
    case = chutedyn.Case(STILL_AIR)
    case["integration.duration"] = 20.0
    case["canopy.aero_table"] = str(CASES / "aeroconical.csv")
    path = tmp_path / "case.json"
    path.write_text(case.to_json())
    out = tmp_path / "se.csv"
    cli("sensitivity", path, "-o", out)
    lines = out.read_text().splitlines()
    names = [l.split(",")[0] for l in lines[1:]]
    se = chutedyn.sensitivity(case)
    assert se.input_names == names
    cols = lines[0].split(",")
    for k, line in enumerate(lines[1:]):
        v = line.split(",")
        if not v[cols.index("descent_rate_m_s_minus")]:
            assert not se.varied[k]  # a base of 0: not varied, its fields empty
            continue
        assert se.varied[k]
        assert float(v[cols.index("base")]) == pytest.approx(se.base_values[k], rel=1e-9)
        low = float(v[cols.index("descent_rate_m_s_minus")])
        assert low == pytest.approx(se.low["descent_rate_m_s"][k], rel=1e-9)
    # Weight over drag: +5 % payload mass, descent rate up by about
    # sqrt(1 + 5/108 * ...) (the payload is 100 of 108 kg).
    k = se.input_names.index("payload.mass")
    ratio = se.high["descent_rate_m_s"][k] / se.base["descent_rate_m_s"][0]
    assert ratio == pytest.approx(math.sqrt((108 + 5) / 108), rel=2e-4)
    with pytest.raises(chutedyn.CaseError, match="fraction"):
        chutedyn.sensitivity(case, fraction=0.5)


def test_modes_vertical_trim_is_weight_over_drag_and_the_cli_report(cli):
    trims = chutedyn.modes(STILL_AIR)
    vertical = trims[0]
    assert vertical["theta_deg"] == pytest.approx(0.0, abs=1e-9)
    assert vertical["descent_rate_m_s"] == pytest.approx(terminal_descent_rate(108.0), rel=1e-9)
    report = cli("modes", STILL_AIR)
    # The report's first mode line: period and damping to its digits.
    line = next(l for l in report.splitlines() if l.strip().startswith("1 "))
    fields = line.split()
    assert vertical["period_s"][0] == pytest.approx(float(fields[3]), abs=5e-4)
    assert vertical["damping_ratio"][0] == pytest.approx(float(fields[4]), abs=5e-5)
    lam = vertical["eigenvalues"][0]
    assert vertical["period_s"][0] == pytest.approx(2 * math.pi / lam.imag, rel=1e-12)
    assert all(np.real(t["eigenvalues"]).max() < 0 for t in trims[:1])  # stable
