"""Where the cells of a sweep run: a local process pool (the default) or a Ray cluster.

A backend only submits :func:`run_cell` calls, reports which have finished and cancels the
rest; the sweep driver (``runner``) is the same for every backend. Both keep their workers
for the whole sweep, so each worker loads the compiled kernels once.
"""

from __future__ import annotations

import concurrent.futures as cf
import multiprocessing
import os
from collections.abc import Hashable, Sequence
from typing import Any, Protocol

from controlcore.errors import ConfigurationError
from controlcore.sweep.cell import CellParams, CellResult, run_cell

Handle = Hashable  # a submitted cell: a Future or a Ray ObjectRef


class Backend(Protocol):
    name: str
    workers: int  # cells run at once

    def submit(self, params: CellParams) -> Handle: ...

    def wait(self, handles: Sequence[Handle], timeout: float) -> list[Handle]:
        """The handles that have finished, waiting at most ``timeout`` seconds for one."""
        ...

    def result(self, handle: Handle) -> CellResult:
        """The result of a finished cell; raises if its worker died."""
        ...

    def cancel(self, handles: Sequence[Handle]) -> None: ...

    def close(self) -> None: ...


def default_workers() -> int:
    return max(1, len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else 1)


class LocalBackend:
    """A ``ProcessPoolExecutor`` of ``workers`` processes (default: one per CPU).

    Workers are forked from a fork server (spawned where there is none), never from the
    calling process, which may be a server with threads of its own.
    """

    name = "local"

    def __init__(self, workers: int | None = None) -> None:
        if workers is not None and workers < 1:
            raise ConfigurationError(f"workers must be >= 1, got {workers}")
        self.workers = workers or default_workers()
        methods = multiprocessing.get_all_start_methods()
        context = multiprocessing.get_context("forkserver" if "forkserver" in methods else "spawn")
        if context.get_start_method() == "forkserver":
            context.set_forkserver_preload(["controlcore.sweep.cell"])  # imported once
        self._pool = cf.ProcessPoolExecutor(self.workers, mp_context=context)

    def submit(self, params: CellParams) -> Handle:
        return self._pool.submit(run_cell, params)

    def wait(self, handles: Sequence[Handle], timeout: float) -> list[Handle]:
        futures: list[cf.Future[CellResult]] = list(handles)  # type: ignore[arg-type]
        done, _ = cf.wait(futures, timeout=timeout, return_when=cf.FIRST_COMPLETED)
        return [f for f in futures if f in done]

    def result(self, handle: Handle) -> CellResult:
        future: cf.Future[CellResult] = handle  # type: ignore[assignment]
        return future.result()

    def cancel(self, handles: Sequence[Handle]) -> None:
        for handle in handles:
            handle.cancel()  # type: ignore[attr-defined]  # a running cell finishes

    def close(self) -> None:
        self._pool.shutdown(wait=False, cancel_futures=True)


class RayBackend:
    """Cells as Ray tasks of one CPU each.

    Uses the Ray instance this process is connected to; otherwise starts one (``address``
    None: a local instance with ``workers`` CPUs; or connects to ``address``) and shuts it
    down again in :meth:`close`. Needs the ``ray`` extra.
    """

    name = "ray"

    def __init__(self, workers: int | None = None, address: str | None = None) -> None:
        try:
            import ray
        except ImportError as exc:
            raise ConfigurationError(
                "the ray backend needs Ray: pip install -c constraints.txt -e .[ray]"
            ) from exc
        self._ray: Any = ray
        self._owned = not ray.is_initialized()
        if self._owned:
            options: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
            if address is None:
                options["num_cpus"] = workers or default_workers()
            ray.init(address=address, **options)
        cpus = int(ray.cluster_resources().get("CPU", 1))
        self.workers = workers or max(1, cpus)
        self._task = ray.remote(num_cpus=1, max_retries=0)(run_cell)

    def submit(self, params: CellParams) -> Handle:
        ref: Handle = self._task.remote(params)
        return ref

    def wait(self, handles: Sequence[Handle], timeout: float) -> list[Handle]:
        ready, _ = self._ray.wait(list(handles), num_returns=1, timeout=timeout)
        if not ready:
            return []
        ready, _ = self._ray.wait(list(handles), num_returns=len(handles), timeout=0)
        return list(ready)

    def result(self, handle: Handle) -> CellResult:
        result: CellResult = self._ray.get(handle)
        return result

    def cancel(self, handles: Sequence[Handle]) -> None:
        for handle in handles:
            self._ray.cancel(handle, force=True)

    def close(self) -> None:
        if self._owned:
            self._ray.shutdown()


def make_backend(name: str, workers: int | None = None, address: str | None = None) -> Backend:
    """``local`` or ``ray`` (``address``: of a Ray cluster; only for ``ray``)."""
    if name == "local":
        if address is not None:
            raise ConfigurationError("address is only for the ray backend")
        return LocalBackend(workers)
    if name == "ray":
        return RayBackend(workers, address)
    raise ConfigurationError(f"unknown sweep backend {name!r}; known: local, ray")
