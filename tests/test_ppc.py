"""Prescribed-performance force control: the band, its safeguards, and a real contact."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controlcore.controllers.ppc import (
    PPCController,
    PPCParameters,
    inverse_transform,
    transform,
)
from controlcore.runtime import RunStatus, Runtime
from controlcore.sim.scene import CellSpec, PlateSpec
from controlcore.skills.document import ProgramDocument
from tests.conftest import ROBOTS


@pytest.mark.parametrize("sign", [1.0, -1.0])
def test_the_band_transformation_and_its_inverse(sign: float) -> None:
    p, steady = 8.0, 3.0
    inside = np.linspace(-steady, p, 23)[1:-1] * sign  # strictly inside the band
    eps = [transform(e, p, steady, sign) for e in inside]
    assert all(np.diff(eps) * sign > 0)  # monotonic in the error
    np.testing.assert_allclose([inverse_transform(x, p, steady, sign) for x in eps], inside,
                               atol=1e-12)  # fmt: skip
    # SPEC section 5's closed forms
    e = 1.2 * sign
    expected = math.log((steady + e) / (p - e)) if sign > 0 else math.log((p + e) / (steady - e))
    assert transform(e, p, steady, sign) == pytest.approx(expected)


def feed(
    controller: PPCController, forces: list[float], target: float, dt: float = 0.008
) -> list[float]:
    return [float(controller.update(np.array([f]), np.array([target]), dt)[0]) for f in forces]


def test_the_time_shift_puts_the_current_error_on_the_new_bound() -> None:
    c = PPCController(PPCParameters(steady=3.0, p0=20.0, decay=5.0, force_tau=0.0))
    feed(c, [0.0] * 100, 45.0)  # e = -45 < 0, beyond p0: the band is shifted at once
    p_eff, _ = c.band(c.state.t)
    assert c.state.sign == -1.0
    assert p_eff == pytest.approx(45.0, rel=1e-9)  # the error lies on the shifted bound
    assert any(a.safeguard == "time_shift" for a in c.activations)


def test_the_safeguards_fire_where_they_should() -> None:
    params = PPCParameters(steady=3.0, p0=10.0, decay=2.0, force_tau=0.0)  # no filter lag
    c = PPCController(params)
    feed(c, [50.0], 45.0)  # e = +5 inside the band (-3, 10)
    assert not c.activations
    feed(c, [57.0] * 5, 45.0)  # e = +12 above the decaying bound, during the transient
    kinds = {a.safeguard for a in c.activations}
    assert {"time_shift", "raise_a"} <= kinds
    assert c.state.a > params.a
    raised = c.state.a
    feed(c, [40.0] * 5, 45.0)  # e = -5 through the steady bound -D: noise, lower the gain
    assert c.state.a < raised
    assert any(a.safeguard == "lower_a" for a in c.activations)
    assert any(a.safeguard == "saturation" for a in c.activations)  # the logit was clipped
    assert all(math.isfinite(u) for u in feed(c, [40.0, 200.0, -50.0], 45.0))


def test_the_gain_stays_within_its_limits() -> None:
    params = PPCParameters(steady=3.0, p0=10.0, a_max=0.003, force_tau=0.0)
    c = PPCController(params)
    feed(c, [50.0] + [57.0 + i for i in range(200)], 45.0)  # ever larger violations
    assert c.state.a <= params.a_max
    c = PPCController(params)
    feed(c, [50.0] + [40.0] * 500, 45.0)
    assert c.state.a >= params.a_min


PRESS = {
    "name": "press",
    "kind": "concurrency",
    "children": [
        {
            "skill": "push",
            "values": {"axis": "-z", "force": 45.0, "controller": "ppc", "band": 3.0},
        },
        {"skill": "hold_pose", "priority": 1},
    ],
    "monitors": [{"kind": "duration", "event": "t", "seconds": 4.0}],
    "ends_on": ["t"],
}
JOB = {"name": "job", "kind": "sequence", "children": [
    {"skill": "move_to", "values": {"position": [0.45, 0.0, 0.13]}},
    {"skill": "move_into_contact", "values": {"direction": "-z", "speed": 0.01,
                                              "contact_force": 2.0}},
    {"skill": "press"}]}  # fmt: skip


@pytest.mark.parametrize("robot", ROBOTS)
def test_45_newton_on_the_10800_plate_without_lift_off_or_overshoot(robot: str) -> None:
    stiffness = 10800.0
    runtime = Runtime(robot, CellSpec(plate=PlateSpec(stiffness=stiffness)))
    doc = ProgramDocument.model_validate({"name": "p", "skills": [PRESS, JOB],
                                          "root": {"skill": "job"}})  # fmt: skip
    record = runtime.run_until_finished(runtime.submit(doc).id, 40.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    rows, _ = runtime.telemetry.since(0)
    entry = next(e["t"] for e in record.events if e["event"] == "contact") + record.started_at
    force = rows["plate_deflection"][rows["t"] > entry] * stiffness  # [N] the spring's force
    assert force.min() > 0.0  # the contact is never lost
    assert force.max() <= 45.0 + 3.0  # never above f_d + D
    assert abs(force[-100:].mean() - 45.0) < 3.0  # and inside the band at the end
    # every safeguard activation is in the run record with its values
    kinds = {e["safeguard"] for e in record.force_events}
    assert kinds and kinds <= {"saturation", "time_shift", "raise_a", "lower_a"}
    assert all({"t", "error", "bound", "a", "path"} <= set(e) for e in record.force_events)
