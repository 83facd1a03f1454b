"""chutedyn.Case: any case-file key read and changed, checked at once."""
import pytest

import chutedyn
from conftest import STILL_AIR, CASES, terminal_descent_rate


def test_case_reads_every_key_of_the_file():
    c = chutedyn.Case(STILL_AIR)
    assert c.name == "aeroconical-still-air"
    assert c["canopy.mass"] == 8.0 and c["initial.theta_deg"] == 30.0
    assert c["wind.type"] == "still"
    assert "payload.distance" in c.keys() and "payload.nope" not in c
    with pytest.raises(KeyError, match="canopy.masss"):
        c["canopy.masss"]


def test_case_change_flies_the_changed_drop():
    c = chutedyn.Case(STILL_AIR)
    c["payload.mass"] = 120.0  # 128 kg in all
    trim = chutedyn.modes(c)[0]
    # The vertical trim's descent rate is weight over drag, exactly.
    assert trim["descent_rate_m_s"] == pytest.approx(terminal_descent_rate(128.0), rel=1e-9)
    assert chutedyn.run(c)["w"][-1] == pytest.approx(terminal_descent_rate(128.0), abs=1e-3)
    # The file is not changed.
    assert chutedyn.Case(STILL_AIR)["payload.mass"] == 100.0


def test_case_refuses_a_bad_value_naming_the_key_and_keeps_the_old():
    c = chutedyn.Case(STILL_AIR)
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = -1.0
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = float("nan")
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = "heavy"
    with pytest.raises(chutedyn.CaseError, match="payload.masss: unknown key"):
        c["payload.masss"] = 1.0
    with pytest.raises(KeyError, match="payloadd"):
        c["payloadd.mass"] = 1.0
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = 10 ** 30  # beyond 64 bits
    assert c["payload.mass"] == 100.0
    assert chutedyn.run(c)["w"][-1] == pytest.approx(terminal_descent_rate(108.0), abs=1e-3)


def test_case_sets_structured_values_and_numpy_numbers():
    import numpy as np
    c = chutedyn.Case(STILL_AIR)
    c["wind"] = {"type": "steady", "velocity": np.array([3.0, 0.0, 0.0])}
    assert c["wind.velocity"] == [3.0, 0.0, 0.0]
    c["payload.mass"] = np.float32(110.0)
    c["integration.duration"] = np.int64(20)
    r = chutedyn.run(c)
    assert r["t"][-1] == pytest.approx(20.0)
    # A steady wind of 3 m/s north: the canopy drifts with the air.
    assert r["x1"][-1] - r["x1"][len(r) // 2] == pytest.approx(3.0 * 10.0, rel=0.02)
    copy = c.copy()
    copy["payload.mass"] = 90.0
    assert c["payload.mass"] == 110.0


def test_case_relative_table_paths_resolve_against_the_file(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # elsewhere: the table is found by the case's folder
    c = chutedyn.Case(str(CASES / "aeroconical-still-air.json"))
    c["canopy.aero_table"] = "flat-circular.csv"
    assert len(chutedyn.run(c)) == 401
    with pytest.raises(chutedyn.CaseError, match="canopy.aero_table"):
        c["canopy.aero_table"] = "no-such-table.csv"


def test_case_keys_reach_into_arrays_and_odd_keys_are_refused(tmp_path):
    c = chutedyn.Case(CASES / "aeroconical-shear.json")
    # A list of objects: its entries by index, in keys() too.
    assert c["wind.sources.0.type"] == "profile"
    assert c["wind.sources.1.type"] == "one_minus_cosine_gust"
    assert "wind.sources.1.type" in c.keys()
    for key in ("canopy..mass", ".canopy", "wind.sources.2.type", "wind.sources.x.type",
                "wind.sources.-1.type", "wind.sources.0000000001.type"):
        with pytest.raises(KeyError):
            c[key]
    # A value changed inside the list flies; a bad one names its key.
    c["wind.sources.1.type"] = "one_minus_cosine_gust"
    with pytest.raises(chutedyn.CaseError, match="wind"):
        c["wind.sources.1.type"] = "tornado"
    with pytest.raises(KeyError):
        c["wind.sources.5.type"] = "profile"
    # Values a case file cannot hold, or that its reader refuses, by key.
    with pytest.raises(chutedyn.CaseError, match="description"):
        c["description"] = object()
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = None
    with pytest.raises(chutedyn.CaseError, match="payload.mass"):
        c["payload.mass"] = True
    with pytest.raises(chutedyn.CaseError, match="a key that is not a str"):
        c["wind"] = {1: "steady"}
    with pytest.raises(chutedyn.CaseError, match="wind"):
        c["wind"] = {"type": "steady", "velocity": [[1.0], [0.0], [0.0]]}
    assert c["wind.sources.1.type"] == "one_minus_cosine_gust"  # nothing changed
    # Membership never raises; a list grows by one at its end only.
    assert "canopy..mass" not in c and "wind.sources.x" not in c and "wind.sources.1" in c
    c["wind.sources.2"] = {"type": "steady", "velocity": [0.0, 2.0, 0.0]}
    assert c["wind.sources.2.velocity"] == [0.0, 2.0, 0.0]
    assert "wind.sources.2.velocity" in c.keys()
    with pytest.raises(KeyError):
        c["wind.sources.4"] = {"type": "steady", "velocity": [0.0, 2.0, 0.0]}
    # Files and arguments that are not cases.
    with pytest.raises(chutedyn.CaseError):
        chutedyn.Case(tmp_path / "no-such-case.json")
    with pytest.raises(TypeError):
        chutedyn.run(42)
    with pytest.raises(chutedyn.CaseError):
        chutedyn.run(str(tmp_path / "no-such-case.json"))
