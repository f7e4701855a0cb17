"""From active constraints to one joint velocity command, with every limit applied.

1. Tasks grouped by priority are solved by recursive null-space projection (posture term,
   if any, in the last null space).
2. Joint position limits: a joint that would come closer than ``limit_margin`` to a limit
   within ``limit_horizon`` seconds gets a guard row on a new top level that caps its rate;
   the tasks are re-solved below it, so they keep their directions where the arm allows.
3. The posture term yields first: it is shortened until the joint velocity limits hold.
4. Cartesian speed limit of the tool, then joint velocity limits: both by uniform scaling of
   the whole command (never per joint, which would change the direction).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc import kernel
from controlcore.itasc.constraint import Constraint
from controlcore.itasc.solver import RANK_TOL, PrioritizedSolver, SolveReport
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

Vector = NDArray[np.float64]


class Resolution(NamedTuple):
    qd: Vector  # shape (nv,) commanded joint velocity [rad/s]
    report: SolveReport  # residuals of the tasks before the uniform scaling
    joint_scale: float  # uniform factor for the joint velocity limits (1 = inactive)
    speed_scale: float  # uniform factor for the Cartesian speed limit (1 = inactive)
    guarded: tuple[str, ...]  # joints held back by their position limits

    @property
    def scale(self) -> float:
        return self.joint_scale * self.speed_scale


def group_by_priority(tasks: Sequence[tuple[int, Task]]) -> list[list[Task]]:
    """Tasks tagged with their priority (0 highest) -> solver levels, highest first."""
    first = tasks[0][0] if tasks else 0
    if all(p == first for p, _ in tasks):
        return [[t for _, t in tasks]]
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
        limits = np.asarray(velocity_limits, dtype=float)
        if limits.shape != (kin.nv,) or not np.all(limits > 0.0):
            raise ValueError(f"velocity_limits must be {kin.nv} positive values, got {limits}")
        if posture is not None and np.shape(posture) != (kin.nq,):
            raise ValueError(f"posture must have {kin.nq} joint positions, got {np.shape(posture)}")
        for name, value in (("limit_horizon", limit_horizon), ("max_tool_speed", max_tool_speed)):
            if not value > 0.0:
                raise ValueError(f"{name} must be > 0, got {value}")
        for name, value in (("limit_margin", limit_margin), ("posture_gain", posture_gain)):
            if not value >= 0.0:
                raise ValueError(f"{name} must be >= 0, got {value}")
        self.kin = kin
        self.solver = PrioritizedSolver(kin.nv, damping, eps)
        self.velocity_limits = limits
        self.tool_frame = tool_frame
        self.max_tool_speed = max_tool_speed
        self.limit_horizon = limit_horizon
        self.posture = None if posture is None else np.asarray(posture, dtype=float)
        self.posture_gain = posture_gain
        self._upper = kin.upper - limit_margin  # shape (nq,) [rad]
        self._lower = kin.lower + limit_margin
        self._zero = np.zeros(kin.nv)

    def resolve_constraints(
        self, constraints: Sequence[Constraint], m: Measurement, dt: float
    ) -> Resolution:
        """Evaluate every constraint at the kinematics' current state and resolve."""
        tasks = [(c.priority, c.task(self.kin, m, dt)) for c in constraints]
        return self.resolve(group_by_priority(tasks), m.q)

    def resolve(self, levels: Sequence[Sequence[Task]], q: Vector) -> Resolution:
        s = self.solver.stacker.stack(levels)
        use_posture = self.posture is not None and self.posture_gain > 0.0
        posture = self.posture_gain * (self.posture - q) if use_posture else self._zero  # type: ignore[operator]
        if not s.tasks and not use_posture:
            return Resolution(self._zero.copy(), SolveReport(), 1.0, 1.0, ())
        qd, level_res, task_res, s_min, damping, speed, joint, guarded, n = kernel.resolve(
            s.psi, s.rate, s.weight, s.level_start, s.task_start, posture, use_posture,
            self.solver.damping, self.solver.eps, RANK_TOL, q, self._lower, self._upper,
            self.limit_horizon, np.ascontiguousarray(self.kin.jacobian(self.tool_frame)[:3]),
            self.max_tool_speed, self.velocity_limits,
        )  # fmt: skip
        names = (
            ()
            if n == 0
            else tuple(name for name, g in zip(self.kin.joint_names, guarded, strict=True) if g)
        )
        return Resolution(
            qd, SolveReport(s, level_res, task_res, s_min, damping), joint, speed, names
        )
