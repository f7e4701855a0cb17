"""Stack the tasks of all levels into one system for the compiled kernel.

A program's task layout (which level, how many rows per task) repeats tick after tick, so the
row indices and the stacking buffers are made once per layout and reused. The buffers are
owned by one :class:`Stacker`, which belongs to one solver and is used by one thread.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc.task import Task

Vector = NDArray[np.float64]
Layout = tuple[tuple[int, int], ...]  # (level index, rows) of every task


class TaskShapeError(ValueError):
    """A task's Jacobian, rate and weights do not fit together or the robot."""


class Stacked(NamedTuple):
    """Tasks of all non-empty levels as one system, with the row where each level and task
    starts, and the caller's index of each level. Valid until the next ``stack`` call."""

    psi: Vector  # (M, nv)
    rate: Vector  # (M,)
    weight: Vector  # (M,)
    level_start: NDArray[np.int64]  # (L + 1,)
    task_start: NDArray[np.int64]  # (T + 1,)
    level_index: tuple[int, ...]  # (L,)
    tasks: tuple[tuple[int, Task], ...]  # (T,) with their level index


class _Buffers(NamedTuple):
    level_start: NDArray[np.int64]
    task_start: NDArray[np.int64]
    level_index: tuple[int, ...]
    psi: Vector
    rate: Vector
    weight: Vector


class Stacker:
    def __init__(self, nv: int, max_layouts: int = 256) -> None:
        self.nv = nv
        self.max_layouts = max_layouts
        self._layouts: dict[Layout, _Buffers] = {}
        empty = np.zeros(0)
        self._empty = Stacked(np.zeros((0, nv)), empty, empty, np.zeros(1, np.int64),
                              np.zeros(1, np.int64), (), ())  # fmt: skip

    def stack(self, levels: Sequence[Sequence[Task]]) -> Stacked:
        nv = self.nv
        flat: list[tuple[int, Task]] = []
        layout: list[tuple[int, int]] = []
        for i, tasks in enumerate(levels):
            for t in tasks:
                m = t.rate.shape[0]
                if t.jacobian.shape != (m, nv) or t.weights.shape != (m,):
                    raise TaskShapeError(
                        f"task {t.name}: jacobian {t.jacobian.shape}, rate {t.rate.shape}, "
                        f"weights {t.weights.shape} do not agree (expected ({m}, {nv}), ({m},), "
                        f"({m},))"
                    )
                flat.append((i, t))
                layout.append((i, m))
        if not flat:
            return self._empty
        key = tuple(layout)
        b = self._layouts.get(key)
        if b is None:
            b = self._buffers(key)
        if len(flat) == 1:  # nothing to copy
            t = flat[0][1]
            return Stacked(t.jacobian, t.rate, t.weights, b.level_start, b.task_start,
                           b.level_index, tuple(flat))  # fmt: skip
        starts = b.task_start
        for k, (_, t) in enumerate(flat):
            a0, a1 = starts[k], starts[k + 1]
            b.psi[a0:a1] = t.jacobian
            b.rate[a0:a1] = t.rate
            b.weight[a0:a1] = t.weights
        return Stacked(b.psi, b.rate, b.weight, b.level_start, b.task_start, b.level_index,
                       tuple(flat))  # fmt: skip

    def _buffers(self, layout: Layout) -> _Buffers:
        level_start, task_start, level_index, rows = [0], [0], [], 0
        for k, (level, m) in enumerate(layout):
            rows += m
            task_start.append(rows)
            if k + 1 == len(layout) or layout[k + 1][0] != level:
                level_start.append(rows)
                level_index.append(level)
        b = _Buffers(
            np.array(level_start, dtype=np.int64),
            np.array(task_start, dtype=np.int64),
            tuple(level_index),
            np.zeros((rows, self.nv)),
            np.zeros(rows),
            np.zeros(rows),
        )
        if len(self._layouts) >= self.max_layouts:
            self._layouts.clear()
        self._layouts[layout] = b
        return b
