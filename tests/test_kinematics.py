"""Pinocchio kinematics: Jacobians against finite differences, FK against MuJoCo."""

from __future__ import annotations

import mujoco
import numpy as np
import pinocchio as pin
import pytest

from controlcore.errors import UnknownNameError
from controlcore.robots import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.sim import SimCell
from tests.conftest import robot


def random_configurations(kin: RobotKinematics, n: int, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    lower = np.maximum(kin.lower, -np.pi)
    upper = np.minimum(kin.upper, np.pi)
    return rng.uniform(lower, upper, size=(n, kin.nq))


@pytest.mark.parametrize("frame", [TCP_FRAME, SENSOR_FRAME])
def test_frame_jacobian_matches_finite_differences(kinematics: RobotKinematics, frame: str) -> None:
    h = 1e-6
    for q in random_configurations(kinematics, 5, seed=1):
        kinematics.update(q)
        jac = kinematics.jacobian(frame)
        pose = kinematics.pose(frame)
        numeric = np.zeros_like(jac)
        for i in range(kinematics.nv):
            dq = np.zeros(kinematics.nq)
            dq[i] = h
            moved = kinematics.forward(q + dq, frame)
            numeric[:3, i] = (moved.translation - pose.translation) / h
            numeric[3:, i] = pin.log3(moved.rotation @ pose.rotation.T) / h
        np.testing.assert_allclose(jac, numeric, atol=1e-5)


def test_pinocchio_tcp_pose_equals_mujoco_site(robot_name: str) -> None:
    profile, description = robot(robot_name)
    kin = RobotKinematics(description, profile)
    cell = SimCell(profile, description)
    for q in random_configurations(kin, 20, seed=2):
        cell.data.qpos[cell.cell_model.qpos_index] = q
        mujoco.mj_kinematics(cell.model, cell.data)
        position, rotation = cell.true_tcp_pose()
        pose = kin.forward(q, TCP_FRAME)
        np.testing.assert_allclose(pose.translation, position, atol=1e-6)
        np.testing.assert_allclose(pose.rotation, rotation, atol=1e-6)


def test_tool_points_down_at_home(kinematics: RobotKinematics, robot_name: str) -> None:
    profile, _ = robot(robot_name)
    pose = kinematics.forward(np.asarray(profile.home), TCP_FRAME)
    np.testing.assert_allclose(pose.rotation[:, 2], [0.0, 0.0, -1.0], atol=1e-3)
    assert pose.translation[2] > 0.2  # above the plate


def test_unknown_frame_lists_known_frames(kinematics: RobotKinematics) -> None:
    with pytest.raises(UnknownNameError, match=r"unknown frame 'tool9'; known: .*tcp"):
        kinematics.frame_id("tool9")
