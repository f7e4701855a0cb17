"""Strict priorities, singularities, limits and the solve report on real robot models."""

from __future__ import annotations

import numpy as np
import pytest

from controlcore.controllers import FeedforwardController, ProportionalController
from controlcore.itasc import Constraint, FrameRegistry, PrioritizedSolver, Task, TaskSpaceResolver
from controlcore.itasc.features import (
    ForceFeature,
    JointPositionFeature,
    PoseFeature,
    PositionFeature,
)
from controlcore.robots import TCP_FRAME, RobotDescription, RobotKinematics
from controlcore.sim import Measurement
from tests.conftest import robot


@pytest.fixture(params=["ur5", "panda"])
def kin(request: pytest.FixtureRequest) -> RobotKinematics:
    profile, description = robot(request.param)
    return RobotKinematics(description, profile)


def at_rest(q: np.ndarray, wrench: np.ndarray | None = None) -> Measurement:
    return Measurement(0.0, q, np.zeros_like(q), np.zeros(6) if wrench is None else wrench)


def world_velocity(name: str, velocity: list[float], priority: int = 0) -> Constraint:
    """The tcp moving with ``velocity`` [m/s] in world axes."""
    world = FrameRegistry().resolve("world", TCP_FRAME)
    feature = PositionFeature(TCP_FRAME, world)
    return Constraint(name, feature, FeedforwardController(), reference=velocity, priority=priority)


def test_a_lower_level_never_changes_the_higher_levels_rate(kin: RobotKinematics) -> None:
    rng = np.random.default_rng(7)
    solver = PrioritizedSolver(kin.nv)
    checked = 0
    for _ in range(20):
        q = rng.uniform(np.maximum(kin.lower, -2.5), np.minimum(kin.upper, 2.5))
        kin.update(q)
        jac = kin.jacobian(TCP_FRAME)
        if np.linalg.svd(jac[:3], compute_uv=False)[-1] < 0.1:
            continue  # near a singularity the top level is damped by design
        top = Task.unweighted("top", jac[:3], rng.normal(size=3))
        rows = kin.nv - 2  # with the top level: one row more than the robot has joints
        conflicting = Task.unweighted("low", rng.normal(size=(rows, kin.nv)), rng.normal(size=rows))
        lowest = Task.unweighted("lowest", jac[3:], rng.normal(size=3))
        alone = solver.solve([[top]]).qd
        stacked = solver.solve([[top], [conflicting], [lowest]], posture=rng.normal(size=kin.nv))
        np.testing.assert_allclose(jac[:3] @ stacked.qd, jac[:3] @ alone, atol=1e-9)
        np.testing.assert_allclose(jac[:3] @ stacked.qd, top.rate, atol=1e-9)
        assert stacked.report.tasks[0].residual < 1e-9
        assert stacked.report.tasks[1].residual > 1e-6  # the conflict shows in the report
        checked += 1
    assert checked >= 10


def test_push_along_z_with_hold_pose_moves_only_along_z(kin: RobotKinematics) -> None:
    profile, _ = robot("ur5" if kin.nq == 6 else "panda")
    q = np.asarray(profile.home)
    kin.update(q)
    frames = FrameRegistry()
    entry = frames.resolve("entry", TCP_FRAME)
    push = Constraint(
        "push",
        ForceFeature(TCP_FRAME, entry, ("fz",)),
        ProportionalController(0.002),  # [m/s per N]
        reference=10.0,
        priority=0,
    )
    hold = Constraint(
        "hold", PoseFeature(TCP_FRAME, entry), ProportionalController(2.0), priority=1
    )
    resolver = TaskSpaceResolver(kin, np.full(kin.nv, 10.0), TCP_FRAME, 1.0)
    for c in (push, hold):
        c.enter(kin)
    resolution = resolver.resolve_constraints([push, hold], at_rest(q), 0.008)
    twist = kin.jacobian(TCP_FRAME) @ resolution.qd
    r = entry.rotation_t
    linear, angular = r @ twist[:3], r @ twist[3:]
    np.testing.assert_allclose(linear[2], 0.002 * 10.0, rtol=1e-9)  # pushes along its z
    np.testing.assert_allclose(linear[:2], 0.0, atol=1e-9)  # the other five axes hold
    np.testing.assert_allclose(angular, 0.0, atol=1e-9)
    assert resolution.report.tasks[0].name == "push" and resolution.report.tasks[0].residual < 1e-9


def test_joint_velocities_stay_bounded_when_stretched_into_a_singularity() -> None:
    profile, description = robot("ur5")
    kin = RobotKinematics(description, profile)
    solver = PrioritizedSolver(kin.nv, damping=0.05, eps=0.05)
    peaks, dampings = [], []
    for elbow in np.linspace(0.4, 0.005, 9):  # elbow straight at 0: the arm is fully stretched
        q = np.array([0.0, -1.2, elbow, -1.0, -1.5708, 0.0])
        kin.update(q)
        outward = kin.placement(TCP_FRAME)[0] / np.linalg.norm(kin.placement(TCP_FRAME)[0])
        rate = np.concatenate([0.5 * outward, np.zeros(3)])  # out, keeping the orientation
        task = Task.unweighted("reach", kin.jacobian(TCP_FRAME), rate)
        solution = solver.solve([[task]])
        peaks.append(np.abs(solution.qd).max())
        dampings.append(solution.report.levels[0].damping)
    assert max(peaks) < 15.0  # [rad/s] for a 0.5 m/s request straight out of the workspace
    assert dampings[-1] > 0.0 and dampings[0] == 0.0  # damping only near the singularity


def test_posture_acts_only_in_the_last_null_space(kin: RobotKinematics) -> None:
    profile, _ = robot("ur5" if kin.nq == 6 else "panda")
    q = np.asarray(profile.home) + 0.1
    kin.update(q)
    move = world_velocity("move", [0.05, 0.0, 0.0])
    base = TaskSpaceResolver(kin, np.full(kin.nv, 10.0), TCP_FRAME, 1.0)
    posture = TaskSpaceResolver(
        kin,
        np.full(kin.nv, 10.0),
        TCP_FRAME,
        1.0,
        posture=np.asarray(profile.home),
        posture_gain=5.0,
    )
    a = base.resolve_constraints([move], at_rest(q), 0.008)
    b = posture.resolve_constraints([move], at_rest(q), 0.008)
    jac = kin.jacobian(TCP_FRAME)[:3]
    np.testing.assert_allclose(jac @ b.qd, jac @ a.qd, atol=1e-9)
    assert np.linalg.norm(b.qd - a.qd) > 1e-3  # and it does move the redundant joints


def test_joint_position_limits_hold_back_only_the_joint_at_its_limit() -> None:
    profile, description = robot("panda")
    kin = RobotKinematics(description, profile)
    q = np.asarray(profile.home).copy()
    q[3] = kin.upper[3] - 0.01  # joint 4 inside its limit margin
    kin.update(q)
    world = FrameRegistry().resolve("world", TCP_FRAME)
    pull = Constraint(
        "pull joint 4",
        JointPositionFeature(kin, [kin.joint_names[3]]),
        FeedforwardController(),
        reference=1.0,
    )
    move = Constraint(
        "move",
        PositionFeature(TCP_FRAME, world),
        FeedforwardController(),
        reference=[0.0, 0.05, 0.0],
        priority=1,
    )
    resolver = TaskSpaceResolver(kin, np.full(kin.nv, 10.0), TCP_FRAME, 1.0, limit_margin=0.02)
    resolution = resolver.resolve_constraints([pull, move], at_rest(q), 0.001)
    assert resolution.guarded == (kin.joint_names[3],)
    assert resolution.qd[3] <= 1e-12  # no motion further into the limit
    jac = kin.jacobian(TCP_FRAME)[:3]
    np.testing.assert_allclose(jac @ resolution.qd, [0.0, 0.05, 0.0], atol=1e-9)  # still met
    names = [t.name for t in resolution.report.tasks]
    assert names == ["pull joint 4", "move"]


def test_cartesian_speed_limit_scales_the_whole_command(kin: RobotKinematics) -> None:
    profile, _ = robot("ur5" if kin.nq == 6 else "panda")
    q = np.asarray(profile.home)
    kin.update(q)
    fast = world_velocity("fast", [0.0, 0.6, 0.8])
    resolver = TaskSpaceResolver(kin, np.full(kin.nv, 100.0), TCP_FRAME, 0.25)
    resolution = resolver.resolve_constraints([fast], at_rest(q), 0.008)
    v = kin.jacobian(TCP_FRAME)[:3] @ resolution.qd
    assert np.linalg.norm(v) == pytest.approx(0.25)
    np.testing.assert_allclose(v / np.linalg.norm(v), [0.0, 0.6, 0.8], atol=1e-9)  # direction kept
    assert resolution.speed_scale == pytest.approx(0.25)


def test_the_posture_yields_before_the_tasks_are_scaled(kin: RobotKinematics) -> None:
    """A strong posture pull must not slow down the task: it is shortened first."""
    profile, _ = robot("ur5" if kin.nq == 6 else "panda")
    q = np.asarray(profile.home) + 0.4
    kin.update(q)
    move = world_velocity("move", [0.1, 0.0, 0.0])
    limits = np.full(kin.nv, 1.0)
    resolver = TaskSpaceResolver(
        kin, limits, TCP_FRAME, 5.0, posture=np.asarray(profile.home), posture_gain=50.0
    )
    resolution = resolver.resolve_constraints([move], at_rest(q), 0.008)
    assert np.all(np.abs(resolution.qd) <= limits + 1e-12)
    np.testing.assert_allclose(
        kin.jacobian(TCP_FRAME)[:3] @ resolution.qd, [0.1, 0.0, 0.0], atol=1e-9
    )
    assert resolution.joint_scale == 1.0


PLANAR_3R = """<robot name="planar3r">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tip"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="100"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="100"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="1 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-10" upper="10" effort="1" velocity="100"/></joint>
  <joint name="tip_joint" type="fixed"><parent link="l3"/><child link="tip"/>
    <origin xyz="1 0 0"/></joint>
</robot>"""


def planar_3r() -> RobotKinematics:
    """The unit-link planar arm of SPEC section 1 as a real Pinocchio model."""
    profile = robot("ur5")[0].model_copy(
        update={"name": "planar3r", "flange_frame": "tip", "home": [0.0] * 3,
                "joint_velocity_limits": [100.0] * 3,
                "tool": robot("ur5")[0].tool.model_copy(update={"length": 1e-9})}
    )  # fmt: skip
    return RobotKinematics(RobotDescription("planar3r", PLANAR_3R, ("base", "tip")), profile)


def test_the_hand_computed_cases_hold_through_the_resolver() -> None:
    """The runtime's path (resolver with its limits) gives SPEC section 1's numbers when no
    limit is active."""
    from tests.test_solver import jacobian_planar

    kin = planar_3r()
    q = np.array([0.3, 0.6, 0.9])
    kin.update(q)
    jac = jacobian_planar(tuple(q))
    np.testing.assert_allclose(kin.jacobian(TCP_FRAME)[:2], jac, atol=1e-12)  # the same arm
    resolver = TaskSpaceResolver(kin, np.full(3, 100.0), TCP_FRAME, 10.0, damping=0.0)
    joints = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    position = [Task.unweighted("pos", jac, np.array([0.1, -0.2]))]
    qd = resolver.resolve([position, [Task.unweighted("j", joints, np.full(2, 0.2))]], q).qd
    np.testing.assert_allclose(qd, [-0.161977, 0.090590, 0.075274], atol=1e-6)
    orientation = [Task.unweighted("orientation", np.ones((1, 3)), np.array([0.5]))]
    qd = resolver.resolve([position, orientation], q).qd
    np.testing.assert_allclose(qd, [0.526278, -1.474094, 1.447816], atol=1e-6)


def test_resolver_settings_are_checked(kin: RobotKinematics) -> None:
    with pytest.raises(ValueError, match=f"velocity_limits must be {kin.nv} positive values"):
        TaskSpaceResolver(kin, np.ones(2), TCP_FRAME, 1.0)
    with pytest.raises(ValueError, match="posture must have"):
        TaskSpaceResolver(kin, np.ones(kin.nv), TCP_FRAME, 1.0, posture=np.zeros(2))
    with pytest.raises(ValueError, match="posture_gain must be >= 0"):
        TaskSpaceResolver(kin, np.ones(kin.nv), TCP_FRAME, 1.0, posture_gain=-1.0)
