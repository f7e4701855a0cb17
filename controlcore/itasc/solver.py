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
    """Per level and per task residuals; the named tuples are built only when read."""

    __slots__ = ("_damping", "_level_res", "_levels", "_s_min", "_stacked", "_task_res", "_tasks")

    def __init__(
        self,
        stacked: Stacked | None = None,
        level_residuals: Vector | None = None,
        task_residuals: Vector | None = None,
        s_min: Vector | None = None,
        damping: Vector | None = None,
    ) -> None:
        empty = np.zeros(0)
        self._stacked = stacked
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
            index = self._stacked.level_index if self._stacked is not None else ()
            self._levels = tuple(
                LevelReport(i, float(self._level_res[k]), float(self._s_min[k]),
                            float(self._damping[k]))
                for k, i in enumerate(index)
            )  # fmt: skip
        return self._levels

    @property
    def tasks(self) -> tuple[TaskReport, ...]:
        if self._tasks is None:
            flat = self._stacked.tasks if self._stacked is not None else ()
            self._tasks = tuple(
                TaskReport(t.name, i, float(self._task_res[k])) for k, (i, t) in enumerate(flat)
            )
        return self._tasks


class Solution(NamedTuple):
    qd: Vector  # shape (nv,) joint velocity [rad/s]
    report: SolveReport


class TaskShapeError(ValueError):
    """A task's Jacobian, rate and weights do not fit together or the robot."""


class Stacked(NamedTuple):
    """Tasks of all non-empty levels as one system, with the row where each level and task
    starts, and the caller's index of each level."""

    psi: Vector  # (M, nv)
    rate: Vector  # (M,)
    weight: Vector  # (M,)
    level_start: NDArray[np.int64]  # (L + 1,)
    task_start: NDArray[np.int64]  # (T + 1,)
    level_index: tuple[int, ...]  # (L,)
    tasks: tuple[tuple[int, Task], ...]  # (T,) with their level index


_LAYOUTS: dict[tuple[tuple[int, int], ...], tuple[NDArray[np.int64], NDArray[np.int64]]] = {}


def _starts(layout: tuple[tuple[int, int], ...]) -> tuple[NDArray[np.int64], NDArray[np.int64]]:
    """First rows of every level and task for ``layout`` ((level, rows) per task), cached:
    a program's task layout repeats tick after tick."""
    cached = _LAYOUTS.get(layout)
    if cached is None:
        level_start, task_start, rows = [0], [0], 0
        for k, (level, m) in enumerate(layout):
            rows += m
            task_start.append(rows)
            if k + 1 == len(layout) or layout[k + 1][0] != level:
                level_start.append(rows)
        cached = (np.array(level_start, dtype=np.int64), np.array(task_start, dtype=np.int64))
        if len(_LAYOUTS) < 4096:
            _LAYOUTS[layout] = cached
    return cached


def stack(levels: Sequence[Sequence[Task]], nv: int) -> Stacked:
    if len(levels) == 1 and len(levels[0]) == 1:  # the common case: one task
        t = levels[0][0]
        m = t.rate.shape[0]
        if t.jacobian.shape == (m, nv) and t.weights.shape == (m,):
            starts = _starts(((0, m),))
            return Stacked(t.jacobian, t.rate, t.weights, starts[0], starts[1], (0,), ((0, t),))
    flat = tuple((i, t) for i, tasks in enumerate(levels) for t in tasks)
    for _, t in flat:
        m = t.rate.shape[0]
        if t.jacobian.shape != (m, nv) or t.weights.shape != (m,):
            raise TaskShapeError(
                f"task {t.name}: jacobian {t.jacobian.shape}, rate {t.rate.shape}, weights "
                f"{t.weights.shape} do not agree (expected ({m}, {nv}), ({m},), ({m},))"
            )
    if not flat:
        empty = np.zeros(0)
        return Stacked(np.zeros((0, nv)), empty, empty, np.zeros(1, np.int64),
                       np.zeros(1, np.int64), (), ())  # fmt: skip
    level_start, task_start = _starts(tuple((i, t.rate.shape[0]) for i, t in flat))
    level_index = tuple(i for i, tasks in enumerate(levels) if tasks)
    if len(flat) == 1:
        t = flat[0][1]
        return Stacked(t.jacobian, t.rate, t.weights, level_start, task_start, level_index, flat)
    return Stacked(
        np.concatenate([t.jacobian for _, t in flat], axis=0),
        np.concatenate([t.rate for _, t in flat]),
        np.concatenate([t.weights for _, t in flat]),
        level_start,
        task_start,
        level_index,
        flat,
    )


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

    def solve(self, levels: Sequence[Sequence[Task]], posture: Vector | None = None) -> Solution:
        s = stack(levels, self.nv)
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
