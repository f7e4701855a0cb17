"""Every feature space: Jacobians against finite differences, axis subsets, wrench transport."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from controlcore.errors import RuntimeStateError, UnknownNameError
from controlcore.itasc import EntryFrame, FrameRegistry, ObjectFrame, so3
from controlcore.itasc.features import (
    AngularVelocityFeature,
    ForceFeature,
    JointPositionFeature,
    LinearVelocityFeature,
    OrientationFeature,
    PoseFeature,
    PositionFeature,
    TorqueFeature,
    rpy_matrix,
)
from controlcore.robots import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.sim import Measurement
from tests.conftest import robot

H = 1e-6


def user_frame() -> ObjectFrame:
    """A fixture frame that is neither at the origin nor aligned with the world."""
    return ObjectFrame("fixture", pin.SE3(rpy_matrix(0.3, -0.5, 1.1), np.array([0.4, -0.2, 0.1])))


def measurement(
    q: np.ndarray, qd: np.ndarray | None = None, wrench: np.ndarray | None = None
) -> Measurement:
    zeros = np.zeros_like(q)
    return Measurement(
        0.0, q, zeros if qd is None else qd, np.zeros(6) if wrench is None else wrench
    )


@pytest.fixture(params=["ur5", "panda"])
def kin(request: pytest.FixtureRequest) -> RobotKinematics:
    profile, description = robot(request.param)
    return RobotKinematics(description, profile)


def configurations(kin: RobotKinematics, n: int = 4, seed: int = 3) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return rng.uniform(np.maximum(kin.lower, -2.5), np.minimum(kin.upper, 2.5), size=(n, kin.nq))


def numeric_jacobian(kin: RobotKinematics, value, q: np.ndarray) -> np.ndarray:  # type: ignore[no-untyped-def]
    kin.update(q)
    y0 = value(q)
    cols = []
    for i in range(kin.nv):
        dq = np.zeros(kin.nq)
        dq[i] = H
        kin.update(q + dq)
        cols.append((value(q + dq) - y0) / H)
    kin.update(q)
    return np.array(cols).T


@pytest.mark.parametrize("axes", [("x", "y", "z"), ("z",), ("x", "z")])
def test_position_jacobian(kin: RobotKinematics, axes: tuple[str, ...]) -> None:
    feature = PositionFeature(TCP_FRAME, user_frame(), axes)
    for q in configurations(kin):
        numeric = numeric_jacobian(kin, lambda x: feature.value(kin, measurement(x)), q)
        np.testing.assert_allclose(feature.jacobian(kin), numeric, atol=1e-5)
        assert feature.jacobian(kin).shape == (len(axes), kin.nv)


@pytest.mark.parametrize("axes", [("rx", "ry", "rz"), ("ry",)])
def test_orientation_jacobian_is_exact_away_from_the_target(
    kin: RobotKinematics, axes: tuple[str, ...]
) -> None:
    feature = OrientationFeature(TCP_FRAME, user_frame(), rpy_matrix(0.2, 0.4, -0.3), axes)
    for q in configurations(kin):
        numeric = numeric_jacobian(kin, lambda x: feature.value(kin, measurement(x)), q)
        np.testing.assert_allclose(feature.jacobian(kin), numeric, atol=1e-5)


def test_orientation_error_is_zero_at_the_target_and_has_no_gimbal_lock(
    kin: RobotKinematics,
) -> None:
    q = configurations(kin, 1)[0]
    kin.update(q)
    _, rotation = kin.placement(TCP_FRAME)
    frame = user_frame()
    at_target = OrientationFeature(TCP_FRAME, frame, frame.rotation_t @ rotation)
    np.testing.assert_allclose(at_target.value(kin, measurement(q)), 0.0, atol=1e-12)
    # pitch = 90 deg is where roll/pitch/yaw angles lose a degree of freedom; rotations do not
    gimbal = OrientationFeature(TCP_FRAME, frame, rpy_matrix(0.0, np.pi / 2, 0.0))
    numeric = numeric_jacobian(kin, lambda x: gimbal.value(kin, measurement(x)), q)
    np.testing.assert_allclose(gimbal.jacobian(kin), numeric, atol=1e-5)


def test_linear_velocity_is_the_rate_of_the_position(kin: RobotKinematics) -> None:
    frame = user_frame()
    velocity = LinearVelocityFeature(TCP_FRAME, frame)
    position = PositionFeature(TCP_FRAME, frame)
    rng = np.random.default_rng(4)
    for q in configurations(kin):
        numeric = numeric_jacobian(kin, lambda x: position.value(kin, measurement(x)), q)
        np.testing.assert_allclose(velocity.jacobian(kin), numeric, atol=1e-5)
        qd = rng.normal(size=kin.nv)
        np.testing.assert_allclose(velocity.value(kin, measurement(q, qd)), numeric @ qd, atol=1e-4)


def test_angular_velocity_is_the_rate_of_the_rotation(kin: RobotKinematics) -> None:
    frame = user_frame()
    feature = AngularVelocityFeature(TCP_FRAME, frame, ("wx", "wy", "wz"))
    for q in configurations(kin):
        kin.update(q)
        _, r0 = kin.placement(TCP_FRAME)
        jac = feature.jacobian(kin).copy()
        numeric = np.zeros_like(jac)
        for i in range(kin.nv):
            dq = np.zeros(kin.nq)
            dq[i] = H
            kin.update(q + dq)
            _, r1 = kin.placement(TCP_FRAME)
            numeric[:, i] = frame.rotation_t @ pin.log3(r1 @ r0.T) / H
        np.testing.assert_allclose(jac, numeric, atol=1e-5)


def test_force_axes_command_the_tool_motion_along_them(kin: RobotKinematics) -> None:
    frame = user_frame()
    force = ForceFeature(TCP_FRAME, frame, ("fz",))
    position = PositionFeature(TCP_FRAME, frame, ("z",))
    for q in configurations(kin):
        numeric = numeric_jacobian(kin, lambda x: position.value(kin, measurement(x)), q)
        np.testing.assert_allclose(force.jacobian(kin), numeric, atol=1e-5)


def world_wrench_at_tcp(kin: RobotKinematics, force_on_tool: np.ndarray) -> np.ndarray:
    """The sensor reading for a force acting on the tool at the tcp (world axes)."""
    p_s, r_s = kin.placement(SENSOR_FRAME)
    p_t, _ = kin.placement(TCP_FRAME)
    moment_about_sensor = np.cross(p_t - p_s, force_on_tool)
    return np.concatenate([r_s.T @ force_on_tool, r_s.T @ moment_about_sensor])


def test_wrench_is_transformed_into_the_constraint_frame(kin: RobotKinematics) -> None:
    q = configurations(kin, 1)[0]
    kin.update(q)
    up = np.array([0.0, 0.0, 10.0])  # the environment pushes the tool up with 10 N
    m = measurement(q, wrench=world_wrench_at_tcp(kin, up))
    world = FrameRegistry().resolve("world", TCP_FRAME)
    np.testing.assert_allclose(
        ForceFeature(TCP_FRAME, world).value(kin, m), [0.0, 0.0, -10.0], atol=1e-9
    )
    frame = user_frame()
    np.testing.assert_allclose(
        ForceFeature(TCP_FRAME, frame).value(kin, m), frame.rotation_t @ -up, atol=1e-9
    )
    # the force acts at the tcp, so it has no moment about the tcp, only about the sensor
    np.testing.assert_allclose(TorqueFeature(TCP_FRAME, frame).value(kin, m), 0.0, atol=1e-9)
    about_sensor = TorqueFeature(SENSOR_FRAME, world).value(kin, m)
    assert np.linalg.norm(about_sensor) > 0.1


def test_joint_position_feature(kin: RobotKinematics) -> None:
    joints = [kin.joint_names[1], kin.joint_names[3]]
    feature = JointPositionFeature(kin, joints)
    q = configurations(kin, 1)[0]
    np.testing.assert_array_equal(feature.value(kin, measurement(q)), q[[1, 3]])
    numeric = numeric_jacobian(kin, lambda x: feature.value(kin, measurement(x)), q)
    np.testing.assert_allclose(feature.jacobian(kin), numeric, atol=1e-9)
    with pytest.raises(UnknownNameError, match="unknown joint 'elbow'"):
        JointPositionFeature(kin, ["elbow"])


def test_unknown_axes_and_frames_are_named() -> None:
    with pytest.raises(UnknownNameError, match=r"unknown position axis 'w'; known: x, y, z"):
        PositionFeature(TCP_FRAME, ObjectFrame("world"), ("x", "w"))
    with pytest.raises(ValueError, match="repeat"):
        PositionFeature(TCP_FRAME, ObjectFrame("world"), ("x", "x"))
    registry = FrameRegistry({"plate": pin.SE3.Identity()})
    with pytest.raises(
        UnknownNameError, match=r"unknown object frame 'table'; known: world, plate, entry"
    ):
        registry.resolve("table", TCP_FRAME)


def test_entry_frame_holds_the_pose_at_entry(kin: RobotKinematics) -> None:
    q = configurations(kin, 1)[0]
    frame = EntryFrame(TCP_FRAME)
    with pytest.raises(RuntimeStateError):
        _ = frame.pose
    kin.update(q)
    feature = PositionFeature(TCP_FRAME, frame)
    assert np.all(np.isnan(feature.value(kin, measurement(q))))  # not entered: no pose yet
    feature.enter(kin)
    np.testing.assert_allclose(feature.value(kin, measurement(q)), 0.0, atol=1e-12)
    kin.update(q + 0.05)
    assert np.linalg.norm(feature.value(kin, measurement(q + 0.05))) > 1e-3


@pytest.mark.parametrize("axes", [("x", "y", "z", "rx", "ry", "rz"), ("z", "rx")])
def test_pose_jacobian(kin: RobotKinematics, axes: tuple[str, ...]) -> None:
    feature = PoseFeature(TCP_FRAME, user_frame(), rpy_matrix(0.1, -0.7, 0.4), axes)
    for q in configurations(kin):
        numeric = numeric_jacobian(kin, lambda x: feature.value(kin, measurement(x)).copy(), q)
        np.testing.assert_allclose(feature.jacobian(kin), numeric, atol=1e-5)


def test_pose_feature_agrees_with_position_and_orientation(kin: RobotKinematics) -> None:
    frame, target = user_frame(), rpy_matrix(0.1, -0.7, 0.4)
    q = configurations(kin, 1)[0]
    kin.update(q)
    m = measurement(q)
    pose = PoseFeature(TCP_FRAME, frame, target)
    parts = (PositionFeature(TCP_FRAME, frame), OrientationFeature(TCP_FRAME, frame, target))
    np.testing.assert_allclose(
        pose.value(kin, m), np.concatenate([p.value(kin, m) for p in parts]), atol=1e-12
    )
    np.testing.assert_allclose(
        pose.jacobian(kin), np.vstack([p.jacobian(kin) for p in parts]), atol=1e-12
    )


def test_rotation_log_and_its_jacobian_match_pinocchio() -> None:
    rng = np.random.default_rng(5)
    angles = np.concatenate([rng.uniform(0, np.pi - 1e-3, 200), 10.0 ** rng.uniform(-9, -3, 50),
                             np.pi - 10.0 ** rng.uniform(-8, -3, 50)])  # fmt: skip
    for angle in angles:
        axis = rng.normal(size=3)
        rotation = pin.exp3(axis / np.linalg.norm(axis) * angle)
        np.testing.assert_allclose(so3.log3(rotation), pin.log3(rotation), atol=1e-7)
        if angle < np.pi - 1e-2:  # Jlog3 is singular at pi
            np.testing.assert_allclose(so3.jlog3(rotation), pin.Jlog3(rotation), atol=1e-8)
