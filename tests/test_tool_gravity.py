"""Tool gravity compensation leaves the contact wrench: zero in free space, any orientation."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from controlcore.itasc import FrameRegistry
from controlcore.itasc.features import ForceFeature, TorqueFeature
from controlcore.robots import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.sensing import ToolGravity
from controlcore.sim import SimCell
from tests.conftest import robot


def test_weight_is_removed_in_any_orientation() -> None:
    gravity = ToolGravity(0.5, np.array([0.0, 0.0, 0.06]))
    rng = np.random.default_rng(8)
    for _ in range(10):
        rotation = pin.exp3(rng.normal(size=3))
        weight = gravity.wrench(rotation)
        np.testing.assert_allclose(rotation @ weight[:3], [0.0, 0.0, -0.5 * 9.81], atol=1e-12)
        np.testing.assert_allclose(gravity.contact(weight, rotation), 0.0, atol=1e-12)


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_a_free_tool_reads_no_contact_force(name: str) -> None:
    profile, description = robot(name)
    cell, kin = SimCell(profile, description), RobotKinematics(description, profile)
    gravity = ToolGravity.of(profile.tool)
    world = FrameRegistry().resolve("world", TCP_FRAME)
    force, torque = ForceFeature(TCP_FRAME, world), TorqueFeature(TCP_FRAME, world)
    q = np.asarray(profile.home) + np.array([0.3, -0.2, 0.3, 0.5, -0.4, 0.6, 0.2][: cell.nq])
    cell.reset(q)
    samples = [cell.step(np.zeros(cell.nq)) for _ in range(100)]
    kin.update(samples[-1].q)
    rotation = kin.placement(SENSOR_FRAME)[1]
    wrench = np.mean([gravity.contact(m.wrench, rotation) for m in samples[50:]], axis=0)
    m = samples[-1]._replace(wrench=wrench)
    raw = samples[-1]
    assert np.linalg.norm(force.value(kin, raw)) > 3.0  # uncompensated: the tool's weight
    np.testing.assert_allclose(force.value(kin, m), 0.0, atol=0.05)
    np.testing.assert_allclose(torque.value(kin, m), 0.0, atol=0.01)
