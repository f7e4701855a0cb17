"""From active constraints to one joint velocity command, with every limit applied.

1. Tasks grouped by priority are solved by the :class:`PrioritizedSolver` (posture term, if
   any, in the last null space).
2. Joint position limits: a joint that would come closer than ``limit_margin`` to a limit
   within ``limit_horizon`` seconds gets a guard row on a new top level that caps its rate;
   the tasks are re-solved below it, so they keep their directions where the arm allows.
3. Cartesian speed limit of the tool, then joint velocity limits: both by uniform scaling of
   the whole command (never per joint, which would change the direction).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc.constraint import Constraint
from controlcore.itasc.solver import PrioritizedSolver, SolveReport
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

Vector = NDArray[np.float64]


class Resolution(NamedTuple):
    qd: Vector  # shape (nv,) commanded joint velocity [rad/s]
    report: SolveReport  # residuals of the tasks (guard level excluded), before scaling
    joint_scale: float  # uniform factor for the joint velocity limits (1 = inactive)
    speed_scale: float  # uniform factor for the Cartesian speed limit (1 = inactive)
    guarded: tuple[str, ...]  # joints held back by their position limits

    @property
    def scale(self) -> float:
        return self.joint_scale * self.speed_scale


def _without_guard(report: SolveReport) -> SolveReport:
    """The report of a solve with the guard on top, numbered as if the guard were not there."""
    return SolveReport(
        tuple(lv._replace(level=lv.level - 1) for lv in report.levels[1:]),
        tuple(t._replace(level=t.level - 1) for t in report.tasks if t.level > 0),
    )


def group_by_priority(tasks: Sequence[tuple[int, Task]]) -> list[list[Task]]:
    """Tasks tagged with their priority (0 highest) -> solver levels, highest first."""
    levels: dict[int, list[Task]] = {}
    for priority, task in tasks:
        levels.setdefault(priority, []).append(task)
    return [levels[p] for p in sorted(levels)]


class TaskSpaceResolver:
    def __init__(
        self,
        kin: RobotKinematics,
        velocity_limits: Vector,
        tool_frame: str,
        max_tool_speed: float,
        *,
        damping: float = 0.05,
        eps: float = 0.05,
        limit_margin: float = 0.02,
        limit_horizon: float = 0.1,
        posture: Vector | None = None,
        posture_gain: float = 0.0,
    ) -> None:
        """velocity_limits: (nv,) [rad/s]; max_tool_speed [m/s]; limit_margin [rad] kept
        from every joint position limit; limit_horizon [s]: how far ahead the guard looks;
        posture: joint positions (nq,) pulled towards with ``posture_gain`` [1/s]."""
        self.kin = kin
        self.solver = PrioritizedSolver(kin.nv, damping, eps)
        self.velocity_limits = np.asarray(velocity_limits, dtype=float)
        self.tool_frame = tool_frame
        self.max_tool_speed = max_tool_speed
        self.limit_margin = limit_margin
        self.limit_horizon = limit_horizon
        self.posture = None if posture is None else np.asarray(posture, dtype=float)
        self.posture_gain = posture_gain
        self._eye = np.eye(kin.nv)
        self._upper = kin.upper - limit_margin  # shape (nq,) [rad]
        self._lower = kin.lower + limit_margin

    def resolve_constraints(
        self, constraints: Sequence[Constraint], m: Measurement, dt: float
    ) -> Resolution:
        """Evaluate every constraint at the kinematics' current state and resolve."""
        tasks = [(c.priority, c.task(self.kin, m, dt)) for c in constraints]
        return self.resolve(group_by_priority(tasks), m.q)

    def resolve(self, levels: Sequence[Sequence[Task]], q: Vector) -> Resolution:
        posture = None
        if self.posture is not None and self.posture_gain > 0.0:
            posture = self.posture_gain * (self.posture - q)
        solution = self.solver.solve(levels, posture)
        qd, report = solution.qd, solution.report
        guarded: list[int] = []
        for _ in range(self.kin.nv):  # each pass guards at least one more joint
            newly = self._approaching_limits(qd, q, guarded)
            if not newly:
                break
            guarded.extend(newly)
            guard = self._guard_task(qd, q, guarded)
            guarded_solution = self.solver.solve([[guard], *levels], posture)
            qd, report = guarded_solution.qd, _without_guard(guarded_solution.report)
        speed_scale = 1.0
        v = self.kin.jacobian(self.tool_frame)[:3] @ qd
        speed = math.sqrt(float(v @ v))
        if speed > self.max_tool_speed:
            speed_scale = self.max_tool_speed / speed
            qd = qd * speed_scale
        ratio = float((np.abs(qd) / self.velocity_limits).max())
        joint_scale = 1.0
        if ratio > 1.0:
            joint_scale = 1.0 / ratio
            qd = qd * joint_scale
        names = tuple(self.kin.joint_names[i] for i in guarded)
        return Resolution(qd, report, joint_scale, speed_scale, names)

    def _bounds(self, q: Vector) -> tuple[Vector, Vector]:
        """Largest allowed joint rates down (<= 0) and up (>= 0) [rad/s]."""
        h = self.limit_horizon
        return np.minimum(self._lower - q, 0.0) / h, np.maximum(self._upper - q, 0.0) / h

    def _approaching_limits(self, qd: Vector, q: Vector, guarded: list[int]) -> list[int]:
        low, high = self._bounds(q)
        over = (qd < low - 1e-12) | (qd > high + 1e-12)
        if not over.any():
            return []
        return [int(i) for i in np.flatnonzero(over) if i not in guarded]

    def _guard_task(self, qd: Vector, q: Vector, guarded: list[int]) -> Task:
        low, high = self._bounds(q)
        idx = np.array(guarded)
        rate = np.clip(qd[idx], low[idx], high[idx])
        return Task("joint limits", self._eye[idx], rate, np.ones(len(idx)))
