"""The prioritized solver on the hand-computed planar cases of SPEC section 1, and limits."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controlcore.itasc import PrioritizedSolver, Task, TaskShapeError, scale_twist


def jacobian_planar(q: tuple[float, ...]) -> np.ndarray:
    """Position Jacobian (2, n) of a planar arm with unit links."""
    c = np.cumsum(q)
    return np.array(
        [
            [-np.sin(c[i:]).sum() for i in range(len(q))],
            [np.cos(c[i:]).sum() for i in range(len(q))],
        ]
    )


def task(jac: np.ndarray, rate: list[float], name: str = "t") -> Task:
    return Task.unweighted(name, np.atleast_2d(jac), np.asarray(rate, dtype=float))


def test_2r_regular_configuration_is_solved_exactly() -> None:
    solver = PrioritizedSolver(2, damping=0.1, eps=0.05)
    qd = solver.solve([[task(jacobian_planar((0.0, math.pi / 2)), [1.0, 0.0])]]).qd
    np.testing.assert_allclose(qd, [0.0, -1.0], atol=1e-6)


def test_2r_singular_configuration_is_damped() -> None:
    solver = PrioritizedSolver(2, damping=0.1, eps=math.inf)
    jac = jacobian_planar((0.0, 0.0))
    np.testing.assert_allclose(solver.solve([[task(jac, [1.0, 0.0])]]).qd, [0.0, 0.0], atol=1e-6)
    np.testing.assert_allclose(
        solver.solve([[task(jac, [0.0, 1.0])]]).qd, [0.399202, 0.199601], atol=1e-6
    )


def test_3r_position_plus_orientation_rate() -> None:
    solver = PrioritizedSolver(3, damping=0.0)
    jac = jacobian_planar((0.3, 0.6, 0.9))
    qd = solver.solve([[task(jac, [0.1, -0.2])], [task(np.ones(3), [0.5])]]).qd
    np.testing.assert_allclose(qd, [0.526278, -1.474094, 1.447816], atol=1e-6)


def test_3r_conflicting_secondary_task_leaves_the_primary_exact() -> None:
    solver = PrioritizedSolver(3, damping=0.0)
    jac = jacobian_planar((0.3, 0.6, 0.9))
    joints = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, 1.0]])
    solution = solver.solve([[task(jac, [0.1, -0.2], "pos")], [task(joints, [0.2, 0.2], "joints")]])
    np.testing.assert_allclose(solution.qd, [-0.161977, 0.090590, 0.075274], atol=1e-6)
    np.testing.assert_allclose(jac @ solution.qd, [0.1, -0.2], atol=1e-12)
    residuals = {t.name: t.residual for t in solution.report.tasks}
    assert residuals["pos"] < 1e-12
    assert residuals["joints"] > 0.01  # the conflict is reported, not hidden


def test_task_shapes_must_agree() -> None:
    solver = PrioritizedSolver(3)
    with pytest.raises(TaskShapeError, match=r"task bad: .* do not agree"):
        solver.solve([[Task("bad", np.zeros((2, 3)), np.zeros(3), np.ones(3))]])
    with pytest.raises(TaskShapeError, match=r"expected \(1, 3\)"):
        solver.solve([[Task.unweighted("wide", np.zeros((1, 4)), np.zeros(1))]])


def test_twist_speed_limit_caps_both_parts() -> None:
    twist = np.array([0.3, 0.4, 0.0, 0.0, 0.0, 0.1])  # |v| = 0.5 m/s
    scaled = scale_twist(twist, max_linear=0.25, max_angular=1.0)
    assert np.linalg.norm(scaled.value[:3]) == pytest.approx(0.25)
    np.testing.assert_allclose(scaled.value, twist * 0.5)


def test_damping_is_reported_only_where_it_acts() -> None:
    """A lower level with more rows than joints left over drops directions, not damps them."""
    solver = PrioritizedSolver(3, damping=0.05, eps=0.05)
    top = Task.unweighted("top", np.eye(3)[:2], np.array([0.1, 0.2]))
    low = Task.unweighted("low", np.eye(3), np.array([0.0, 0.0, 0.3]))
    levels = solver.solve([[top], [low]]).report.levels
    assert [lv.damping for lv in levels] == [0.0, 0.0]
