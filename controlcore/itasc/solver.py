"""Prioritized task-space solver: strict priorities by recursive null-space projection.

For levels ``i = 1..k`` (highest first), with ``A_i = W_i Psi_i P_{i-1}``::

    qd_i = qd_{i-1} + A_i^# W_i (yd_i - Psi_i qd_{i-1})     (damped inverse)
    P_i  = P_{i-1} - A_i^+ A_i                             (truncated-SVD projector)
    qd   = qd_k + P_k p                                    (optional posture rate p)

Several tasks on one level are stacked. The projectors come from an undamped truncated SVD,
so they stay idempotent and a lower level cannot change a higher level's task rate. The
arithmetic runs in the compiled :mod:`controlcore.itasc.kernel`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc import kernel
from controlcore.itasc.stacking import Stacked, Stacker
from controlcore.itasc.task import Task

Vector = NDArray[np.float64]

RANK_TOL = 1e-10  # singular values below RANK_TOL * max(1, s_max) count as zero


class TaskReport(NamedTuple):
    name: str
    level: int
    residual: float  # || Psi qd - yd || with the final qd, in the task's own units


class LevelReport(NamedTuple):
    level: int
    residual: float  # stacked residual of the level
    min_singular_value: float  # of W Psi P on this level
    damping: float  # largest damping applied on this level


class SolveReport:
    """Per level and per task residuals; the named tuples are built only when read (the
    control tick reads just the top residual and the damping)."""

    __slots__ = ("_damping", "_level_index", "_level_res", "_levels", "_names", "_s_min",
                 "_task_res", "_tasks")  # fmt: skip

    def __init__(
        self,
        stacked: Stacked | None = None,
        level_residuals: Vector | None = None,
        task_residuals: Vector | None = None,
        s_min: Vector | None = None,
        damping: Vector | None = None,
    ) -> None:
        empty = np.zeros(0)
        self._level_index = stacked.level_index if stacked is not None else ()
        self._names = tuple((i, t.name) for i, t in stacked.tasks) if stacked is not None else ()
        self._level_res = empty if level_residuals is None else level_residuals
        self._task_res = empty if task_residuals is None else task_residuals
        self._s_min = empty if s_min is None else s_min
        self._damping = empty if damping is None else damping
        self._levels: tuple[LevelReport, ...] | None = None
        self._tasks: tuple[TaskReport, ...] | None = None

    @property
    def top_residual(self) -> float:
        """Residual of the highest level (0 without tasks)."""
        return float(self._level_res[0]) if self._level_res.size else 0.0

    @property
    def max_damping(self) -> float:
        return float(self._damping.max()) if self._damping.size else 0.0

    @property
    def levels(self) -> tuple[LevelReport, ...]:
        if self._levels is None:
            self._levels = tuple(
                LevelReport(i, float(self._level_res[k]), float(self._s_min[k]),
                            float(self._damping[k]))
                for k, i in enumerate(self._level_index)
            )  # fmt: skip
        return self._levels

    @property
    def tasks(self) -> tuple[TaskReport, ...]:
        if self._tasks is None:
            self._tasks = tuple(
                TaskReport(name, i, float(self._task_res[k]))
                for k, (i, name) in enumerate(self._names)
            )
        return self._tasks


class Solution(NamedTuple):
    qd: Vector  # shape (nv,) joint velocity [rad/s]
    report: SolveReport


def report(s: Stacked, qd: Vector, s_min: Vector, damping: Vector) -> SolveReport:
    """Residuals of every level and task with ``qd``."""
    if not s.tasks:
        return SolveReport()
    level_res = kernel.residuals(s.psi, s.rate, qd, s.level_start)
    task_res = kernel.residuals(s.psi, s.rate, qd, s.task_start)
    return SolveReport(s, level_res, task_res, s_min, damping)


class PrioritizedSolver:
    """damping: lam of the damped inverse; eps: singular value where damping starts."""

    def __init__(self, nv: int, damping: float = 0.05, eps: float = 0.05) -> None:
        if damping < 0.0 or eps <= 0.0:
            raise ValueError(f"damping must be >= 0 and eps > 0, got {damping}, {eps}")
        self.nv = nv
        self.damping = damping
        self.eps = eps
        self._no_posture = np.zeros(nv)
        self.stacker = Stacker(nv)

    def solve(self, levels: Sequence[Sequence[Task]], posture: Vector | None = None) -> Solution:
        s = self.stacker.stack(levels)
        if not s.tasks:
            qd = np.zeros(self.nv) if posture is None else np.asarray(posture, dtype=float)
            return Solution(qd, SolveReport())
        tasks_qd, null_posture, s_min, damping = kernel.solve_levels(
            s.psi, s.rate, s.weight, s.level_start,
            self._no_posture if posture is None else np.asarray(posture, dtype=float),
            posture is not None, self.damping, self.eps, RANK_TOL,
        )  # fmt: skip
        qd = tasks_qd + null_posture
        return Solution(qd, report(s, qd, s_min, damping))
