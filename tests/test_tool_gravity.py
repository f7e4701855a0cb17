"""Tool gravity compensation leaves the contact wrench: zero in free space, any orientation."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from controlcore.itasc import FrameRegistry
from controlcore.itasc.features import ForceFeature, TorqueFeature
from controlcore.robots import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.sensing import ToolGravity, estimate_bias
from controlcore.sim import Measurement, SimCell
from tests.conftest import robot


def test_weight_is_removed_in_any_orientation() -> None:
    gravity = ToolGravity(0.5, np.array([0.0, 0.0, 0.06]))
    rng = np.random.default_rng(8)
    for _ in range(10):
        rotation = pin.exp3(rng.normal(size=3))
        weight = gravity.wrench(rotation)
        np.testing.assert_allclose(rotation @ weight[:3], [0.0, 0.0, -0.5 * 9.81], atol=1e-12)
        np.testing.assert_allclose(gravity.contact(weight, rotation), 0.0, atol=1e-12)


@pytest.mark.parametrize("name", ["ur5", "panda", "xarm7"])
def test_a_tared_free_tool_reads_no_contact_force_in_another_pose(name: str) -> None:
    """Tare at home (bias = reading - weight), then turn the tool: the weight moves to other
    axes, the bias does not, and the contact wrench stays zero."""
    profile, description = robot(name)
    cell, kin = SimCell(profile, description), RobotKinematics(description, profile)
    gravity = ToolGravity.of(profile.tool)

    def still(q: np.ndarray, n: int) -> tuple[list[np.ndarray], list[np.ndarray]]:
        cell.reset(q)
        samples = [cell.step(np.zeros(cell.nq)) for _ in range(n)]
        kin.update(samples[-1].q)
        rotation = kin.placement(SENSOR_FRAME)[1]
        return [m.wrench for m in samples[n // 2 :]], [rotation] * (n - n // 2)

    bias = estimate_bias(*still(np.asarray(profile.home), 100), gravity)
    np.testing.assert_allclose(
        bias, profile.ft_sensor.bias, atol=0.05 + 3 * profile.ft_sensor.noise_force / 7
    )
    turned = np.asarray(profile.home) + np.array([0.3, -0.2, 0.3, 0.5, -0.4, 0.6, 0.2][: cell.nq])
    wrenches, rotations = still(turned, 100)
    contact = np.mean(
        [gravity.contact(w - bias, r) for w, r in zip(wrenches, rotations, strict=True)], axis=0
    )
    world = FrameRegistry().resolve("world", TCP_FRAME)
    m = Measurement(0.0, turned, np.zeros(cell.nq), contact)
    noise = profile.ft_sensor.noise_force
    np.testing.assert_allclose(
        ForceFeature(TCP_FRAME, world).value(kin, m), 0.0, atol=0.05 + noise / 2
    )
    lever = profile.tool.length  # force noise in the bias turns into torque about the tcp
    np.testing.assert_allclose(
        TorqueFeature(TCP_FRAME, world).value(kin, m), 0.0, atol=0.02 + lever * noise / 2
    )
