"""Prioritized task-space solver: strict priorities by recursive null-space projection.

For levels ``i = 1..k`` (highest first), with ``A_i = W_i Psi_i P_{i-1}``::

    qd_i = qd_{i-1} + A_i^# W_i (yd_i - Psi_i qd_{i-1})     (damped inverse)
    P_i  = P_{i-1} - A_i^+ A_i                             (truncated-SVD projector)
    qd   = qd_k + P_k p                                    (optional posture rate p)

Several tasks on one level are stacked. The projectors come from an undamped truncated SVD,
so they stay idempotent and a lower level cannot change a higher level's task rate.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc.pinv import invert
from controlcore.itasc.task import Task

Vector = NDArray[np.float64]


class TaskReport(NamedTuple):
    name: str
    level: int
    residual: float  # || Psi qd - yd || with the final qd, in the task's own units


class LevelReport(NamedTuple):
    level: int
    residual: float  # stacked residual of the level
    min_singular_value: float  # of W Psi P on this level
    damping: float  # largest damping applied on this level


class SolveReport(NamedTuple):
    levels: tuple[LevelReport, ...]
    tasks: tuple[TaskReport, ...]


class Solution(NamedTuple):
    qd: Vector  # shape (nv,) joint velocity [rad/s]
    report: SolveReport


class TaskShapeError(ValueError):
    """A task's Jacobian, rate and weights do not fit together or the robot."""


class PrioritizedSolver:
    """damping: lam of the damped inverse; eps: singular value where damping starts."""

    def __init__(self, nv: int, damping: float = 0.05, eps: float = 0.05) -> None:
        if damping < 0.0 or eps <= 0.0:
            raise ValueError(f"damping must be >= 0 and eps > 0, got {damping}, {eps}")
        self.nv = nv
        self.damping = damping
        self.eps = eps
        self._eye = np.eye(nv)

    def solve(self, levels: Sequence[Sequence[Task]], posture: Vector | None = None) -> Solution:
        nv = self.nv
        qd = np.zeros(nv)
        projector: Vector | None = None  # None stands for the identity
        used = [i for i, tasks in enumerate(levels) if tasks]
        stacked: list[tuple[int, Vector, Vector, float, float]] = []
        for i in used:
            psi, rate, w = _stack(levels[i], nv)
            a = w[:, None] * (psi if projector is None else psi @ projector)
            inv = invert(a, self.damping, self.eps)
            qd = qd + inv.damped @ (w * (rate - psi @ qd))
            if i != used[-1] or posture is not None:  # the last projector is needed only then
                basis = inv.range_basis
                projector = (self._eye if projector is None else projector) - basis @ basis.T
            stacked.append((i, psi, rate, inv.min_singular_value, inv.max_damping))
        if posture is not None:
            qd = qd + (posture if projector is None else projector @ posture)
        return Solution(qd, _report(levels, stacked, qd))


def _stack(tasks: Sequence[Task], nv: int) -> tuple[Vector, Vector, Vector]:
    """Jacobian (m, nv), rate (m,) and weights (m,) of the tasks of one level."""
    for t in tasks:
        m = t.rate.shape[0]
        if t.jacobian.shape != (m, nv) or t.weights.shape != (m,):
            raise TaskShapeError(
                f"task {t.name}: jacobian {t.jacobian.shape}, rate {t.rate.shape}, weights "
                f"{t.weights.shape} do not agree (expected ({m}, {nv}), ({m},), ({m},))"
            )
    if len(tasks) == 1:
        return tasks[0].jacobian, tasks[0].rate, tasks[0].weights
    return (
        np.concatenate([t.jacobian for t in tasks], axis=0),
        np.concatenate([t.rate for t in tasks]),
        np.concatenate([t.weights for t in tasks]),
    )


def _report(
    levels: Sequence[Sequence[Task]],
    stacked: list[tuple[int, Vector, Vector, float, float]],
    qd: Vector,
) -> SolveReport:
    """Residuals of every level and task with the final ``qd``."""
    level_reports = []
    task_reports = []
    for i, psi, rate, s_min, damping in stacked:
        r = psi @ qd - rate
        level_residual = math.sqrt(float(r @ r))
        level_reports.append(LevelReport(i, level_residual, s_min, damping))
        tasks = levels[i]
        if len(tasks) == 1:
            task_reports.append(TaskReport(tasks[0].name, i, level_residual))
            continue
        row = 0
        for t in tasks:
            m = t.rate.shape[0]
            seg = r[row : row + m]
            task_reports.append(TaskReport(t.name, i, math.sqrt(float(seg @ seg))))
            row += m
    return SolveReport(tuple(level_reports), tuple(task_reports))
