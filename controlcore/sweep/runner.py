"""The sweep driver: the grid's cells through a backend, with progress and cancellation.

One code path for every backend: at most ``backend.workers`` cells are in flight (the
costliest first), the rest wait here, so a cancellation leaves only the running cells to
finish (their results are kept) and marks every other cell cancelled. Results are ordered by
cell index and do not depend on the backend, the number of workers or the order cells
finish in.
"""

from __future__ import annotations

import itertools
import time
import uuid
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from controlcore.robots.profile import load_profile
from controlcore.sweep.backends import Backend, Handle, LocalBackend
from controlcore.sweep.cell import CellKey, CellParams, CellResult, CellStatus
from controlcore.sweep.spec import SweepSpec

POLL = 0.2  # [s] how often a waiting driver looks at the cancel request


@dataclass(frozen=True)
class SweepProgress:
    done: int  # cells finished (whatever their status)
    total: int
    last: CellResult | None  # the cell that just finished


@dataclass(frozen=True)
class SweepResult:
    id: str
    spec: SweepSpec
    cells: tuple[CellResult, ...]  # by index, every cell of the grid
    cancelled: bool  # cancelled before every cell ran (those cells have status cancelled)
    backend: str
    workers: int
    wall_time: float  # [s] of the whole sweep

    def to_dict(self) -> dict[str, Any]:
        return {
            "id": self.id,
            "spec": self.spec.model_dump(mode="json"),
            "cells": [c.to_dict() for c in self.cells],
            "cancelled": self.cancelled,
            "backend": self.backend,
            "workers": self.workers,
            "wall_time": self.wall_time,
        }

    @staticmethod
    def from_dict(data: dict[str, Any]) -> SweepResult:
        return SweepResult(
            id=data["id"],
            spec=SweepSpec.from_dict(data["spec"], stored=True),
            cells=tuple(CellResult.from_dict(c) for c in data["cells"]),
            cancelled=data["cancelled"],
            backend=data["backend"],
            workers=data["workers"],
            wall_time=data["wall_time"],
        )


def plan_cells(spec: SweepSpec) -> list[CellParams]:
    """Every cell of the grid, in the order variant, robot, stiffness, latency, noise,
    repetition; repetition r has the seed ``spec.seed + r``."""
    g = spec.grid
    base = spec.base_program()
    programs = {v: spec.program_for(v, base) for v in g.variants}
    axes = itertools.product(
        g.variants, g.robots, g.stiffness, g.latency_cycles, g.noise_force,
        range(spec.repetitions),
    )  # fmt: skip
    return [
        CellParams(
            index=i,
            key=CellKey(robot, variant, stiffness, latency, noise, rep),
            seed=spec.seed + rep,
            program=programs[variant],
            cell=spec.cell,
            max_time=spec.max_time,
            stop_when_settled=spec.stop_when_settled,
        )
        for i, (variant, robot, stiffness, latency, noise, rep) in enumerate(axes)
    ]


def run_sweep(
    spec: SweepSpec,
    backend: Backend | None = None,
    *,
    workers: int | None = None,
    progress: Callable[[SweepProgress], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
    sweep_id: str | None = None,
) -> SweepResult:
    """Run every cell of ``spec``; blocks until done or cancelled.

    backend: default a :class:`LocalBackend` of ``workers`` processes, closed at the end (a
    given backend stays open). progress: called after every finished cell, in the calling
    thread. should_stop: polled; once true, no more cells start (e.g. ``event.is_set``).
    """
    started = time.perf_counter()
    own = backend is None
    runner: Backend = LocalBackend(workers) if backend is None else backend
    cells = plan_cells(spec)
    waiting = deque(_costliest_first(cells))
    running: dict[Handle, CellParams] = {}
    results: dict[int, CellResult] = {}
    stop = should_stop or (lambda: False)
    cancelled = False
    try:
        while waiting or running:
            if stop():
                cancelled = True
                break
            finished: list[CellResult] = []
            while waiting and len(running) < runner.workers:
                params = waiting.popleft()
                try:
                    running[runner.submit(params)] = params
                except Exception as exc:  # e.g. a broken pool: this cell's error
                    finished.append(_error(params, f"could not submit: {exc!r}"))
            for handle in runner.wait(list(running), POLL) if running else []:
                params = running.pop(handle)
                finished.append(_result(runner, handle, params))
            for result in finished:
                results[result.index] = result
                if progress is not None:
                    progress(SweepProgress(len(results), len(cells), result))
        if cancelled:
            runner.cancel(list(running))
            for params in [*running.values(), *waiting]:
                results[params.index] = CellResult.cancelled(params)
    finally:
        if own:
            runner.close()
    return SweepResult(
        id=sweep_id or uuid.uuid4().hex[:12],
        spec=spec,
        cells=tuple(results[c.index] for c in cells),
        cancelled=cancelled,
        backend=runner.name,
        workers=runner.workers,
        wall_time=time.perf_counter() - started,
    )


def _costliest_first(cells: list[CellParams]) -> list[CellParams]:
    """Cells by control rate, highest first (ticks per simulated second, the cost of a cell),
    so the slowest cells do not start last and leave the other workers idle at the end."""
    rates = {r: load_profile(r).control_rate_hz for r in {c.key.robot for c in cells}}
    return sorted(cells, key=lambda c: -rates[c.key.robot])  # stable: grid order otherwise


def _result(backend: Backend, handle: Handle, params: CellParams) -> CellResult:
    """The cell's result; a dead worker is that cell's error, not the sweep's."""
    try:
        return backend.result(handle)
    except Exception as exc:  # the worker process died or the task could not run
        return _error(params, f"worker failed: {type(exc).__name__}: {exc}")


def _error(params: CellParams, reason: str) -> CellResult:
    return CellResult(params.index, params.key, params.seed, CellStatus.ERROR, reason)
