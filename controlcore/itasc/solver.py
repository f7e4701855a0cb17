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
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc.pinv import invert
from controlcore.itasc.task import Task

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class TaskReport:
    name: str
    level: int
    residual: float  # || Psi qd - yd || with the final qd, in the task's own units


@dataclass(frozen=True)
class LevelReport:
    level: int
    residual: float  # stacked residual of the level
    min_singular_value: float  # of W Psi P on this level
    damping: float  # largest damping applied on this level


@dataclass(frozen=True)
class SolveReport:
    levels: tuple[LevelReport, ...]
    tasks: tuple[TaskReport, ...]


@dataclass(frozen=True)
class Solution:
    qd: Vector  # shape (nv,) joint velocity [rad/s]
    report: SolveReport


class PrioritizedSolver:
    """damping: lam of the damped inverse; eps: singular value where damping starts."""

    def __init__(self, nv: int, damping: float = 0.05, eps: float = 0.05) -> None:
        if damping < 0.0 or eps <= 0.0:
            raise ValueError(f"damping must be >= 0 and eps > 0, got {damping}, {eps}")
        self.nv = nv
        self.damping = damping
        self.eps = eps

    def solve(self, levels: Sequence[Sequence[Task]], posture: Vector | None = None) -> Solution:
        nv = self.nv
        qd = np.zeros(nv)
        projector: Vector | None = None  # None stands for the identity
        stacked: list[tuple[int, Vector, Vector, float, float]] = []
        for i, tasks in enumerate(levels):
            if not tasks:
                continue
            if len(tasks) == 1:
                psi, rate, w = tasks[0].jacobian, tasks[0].rate, tasks[0].weights
            else:
                psi = np.vstack([t.jacobian for t in tasks])  # shape (m, nv)
                rate = np.concatenate([t.rate for t in tasks])  # shape (m,)
                w = np.concatenate([t.weights for t in tasks])
            a = w[:, None] * (psi if projector is None else psi @ projector)
            inv = invert(a, self.damping, self.eps)
            qd = qd + inv.damped @ (w * (rate - psi @ qd))
            basis = inv.range_basis
            projector = (np.eye(nv) if projector is None else projector) - basis @ basis.T
            stacked.append((i, psi, rate, inv.min_singular_value, inv.max_damping))
        if posture is not None:
            qd = qd + (posture if projector is None else projector @ posture)
        return Solution(qd, _report(levels, stacked, qd))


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
        level_reports.append(LevelReport(i, math.sqrt(float(r @ r)), s_min, damping))
        row = 0
        for t in levels[i]:
            m = t.rate.shape[0]
            seg = r[row : row + m]
            task_reports.append(TaskReport(t.name, i, math.sqrt(float(seg @ seg))))
            row += m
    return SolveReport(tuple(level_reports), tuple(task_reports))
