"""chutedyn.Simulator: stepped from Python, snapshots as bytes."""
import numpy as np
import pytest

import chutedyn
from conftest import STILL_AIR, STEERABLE


def test_simulator_steps_are_the_runs_rows():
    r = chutedyn.run(STILL_AIR)
    s = chutedyn.Simulator(STILL_AIR)
    for k in (1, 10, 400):
        s.step(10 * k - s.steps)  # output every 10 steps
        row = s.row()
        assert s.t == pytest.approx(k * 0.1)
        assert [row[name] for name in r.columns] == list(r.data[k])  # bit for bit


def test_simulator_snapshot_rewinds_bit_for_bit():
    s = chutedyn.Simulator(STEERABLE, scalar="float")
    s.step(150)
    s.command("turn", 0.5)
    snap = s.snapshot()
    assert isinstance(snap, bytes)
    s.step(300)
    ahead = (s.state.copy(), s.position("turn"), s.t)
    s.restore(snap)
    assert s.steps == 150
    s.step(300)
    assert np.array_equal(s.state, ahead[0]) and s.position("turn") == ahead[1]


def test_simulator_refuses_a_snapshot_of_another_configuration():
    a = chutedyn.Simulator(STILL_AIR)
    a.step(5)
    c = chutedyn.Case(STILL_AIR)
    c["payload.mass"] = 101.0
    b = chutedyn.Simulator(c)
    with pytest.raises(chutedyn.CaseError, match="snapshot"):
        b.restore(a.snapshot())
    with pytest.raises(chutedyn.CaseError, match="snapshot"):
        chutedyn.Simulator(STILL_AIR, scalar="float").restore(a.snapshot())
    with pytest.raises(chutedyn.CaseError, match="snapshot"):
        b.restore(a.snapshot()[:-1])
    with pytest.raises(chutedyn.CaseError, match="snapshot"):
        b.restore(b"")
    assert b.steps == 0


def test_simulator_commands_steer_the_canopy():
    s = chutedyn.Simulator(STEERABLE)
    assert s.channels == ["slip_x", "slip_y", "turn"]
    heading = s.row()["psi"]
    s.command("turn", 1.0)
    s.step(600)
    assert s.command_in_effect("turn") == 1.0
    assert 0.9 < s.position("turn") <= 1.0  # lag 0.5 s: past 3 time constants at 6 s
    assert abs(s.row()["psi"] - heading) > 5.0  # deg: it turned
    with pytest.raises(KeyError, match="brake"):
        s.command("brake", 0.1)
    with pytest.raises(IndexError):
        s.command(3, 0.1)
    with pytest.raises(chutedyn.CaseError, match="not finite|command"):
        s.command(0, float("nan"))


def test_simulator_refuses_a_call_beyond_the_step_limit():
    s = chutedyn.Simulator(STILL_AIR)
    with pytest.raises(chutedyn.CaseError, match="limit"):
        s.step(10 ** 8 + 1)
    with pytest.raises(TypeError):
        s.step(-1)
    assert s.steps == 0


def test_simulator_failed_step_changes_nothing():
    # A 1.5 s step cannot follow the canopy: a step fails, and the state is
    # the one before it.
    s = chutedyn.Simulator(STILL_AIR, step=1.5)
    before = s.state.copy()
    with pytest.raises(chutedyn.StepError, match="t = "):
        s.step(1000)
    assert s.steps < 1000
    snap = s.snapshot()
    state = s.state.copy()
    assert np.all(np.isfinite(state))
    with pytest.raises(chutedyn.StepError):
        s.step(1)
    assert np.array_equal(s.state, state) and s.snapshot() == snap
    s.reset()
    assert s.steps == 0 and np.array_equal(s.state, before)


def test_simulator_refuses_a_bad_scalar_or_step_and_flies_quaternions():
    with pytest.raises(chutedyn.CaseError, match="scalar"):
        chutedyn.Simulator(STILL_AIR, scalar="half")
    for bad in (0.0, -0.01, float("inf"), float("nan")):
        with pytest.raises(chutedyn.CaseError, match="step"):
            chutedyn.Simulator(STILL_AIR, step=bad)
    c = chutedyn.Case(STILL_AIR)
    c["model"] = {"attitude": "quaternion"}
    for scalar in ("float", "double"):
        q = chutedyn.Simulator(c, scalar=scalar)
        e = chutedyn.Simulator(STILL_AIR, scalar=scalar)
        q.step(400)
        e.step(400)
        # The same drop in either attitude form, to the integrator's error.
        assert q.row()["w"] == pytest.approx(e.row()["w"], rel=1e-4)
        assert q.row()["theta"] == pytest.approx(e.row()["theta"], abs=1e-3)
    steerable = chutedyn.Simulator(STEERABLE)
    with pytest.raises(KeyError, match="no-such-channel"):
        steerable.command("no-such-channel", 0.5)
    for index in (-1, 3):
        with pytest.raises(IndexError, match="3 control channels"):
            steerable.command(index, 0.5)
