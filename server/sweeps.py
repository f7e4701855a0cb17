"""Sweeps in the server: a queue of sweep specs run one after the other on a thread of their
own, so a request only starts, watches, cancels or reads a sweep.

Meant to be built in the app's lifespan and mounted later as ``POST /api/v1/sweeps``
(``start``; the body through ``SweepSpec.from_dict``, a ``SweepSpecError`` answered 422
naming the field), ``GET /api/v1/sweeps/{id}`` (``progress``),
``POST /api/v1/sweeps/{id}/cancel`` and ``GET /api/v1/sweeps/{id}/report`` (``result``
through ``build_report``).
"""

from __future__ import annotations

import dataclasses
import enum
import logging
import queue
import threading
import uuid
from collections.abc import Callable
from dataclasses import dataclass

from controlcore.errors import RuntimeStateError
from controlcore.sweep import Backend, SweepProgress, SweepResult, SweepSpec, SweepStore, run_sweep
from controlcore.sweep.backends import LocalBackend

log = logging.getLogger(__name__)


class SweepState(enum.StrEnum):
    QUEUED = "queued"
    RUNNING = "running"
    FINISHED = "finished"
    CANCELLED = "cancelled"
    FAILED = "failed"  # the sweep itself (not a cell) could not run

    @property
    def final(self) -> bool:
        return self in (SweepState.FINISHED, SweepState.CANCELLED, SweepState.FAILED)


@dataclass(frozen=True)
class SweepStatus:
    id: str
    name: str
    state: SweepState
    done: int  # cells finished
    total: int
    last_cell: str = ""  # robot, variant, stiffness and status of the cell that just ended
    error: str = ""


class SweepService:
    """start(spec) -> id, progress(id), cancel(id), result(id); results go to ``store``.

    backend: builds the backend of each sweep (default: a local pool of ``workers``
    processes; keep it small beside the real-time loop). Call :meth:`close` at shutdown.
    """

    def __init__(
        self,
        store: SweepStore,
        workers: int = 1,
        backend: Callable[[], Backend] | None = None,
        publish: Callable[[SweepStatus], None] | None = None,
    ) -> None:
        """publish: called with every change of a sweep's status (e.g. onto the stream)."""
        self.store = store
        self._publish = publish
        self._backend = backend or (lambda: LocalBackend(workers))
        self._lock = threading.Lock()  # guards _status and _stops
        self._status: dict[str, SweepStatus] = {}
        self._stops: dict[str, threading.Event] = {}
        self._queue: queue.SimpleQueue[tuple[str, SweepSpec] | None] = queue.SimpleQueue()
        self._thread = threading.Thread(target=self._work, name="sweeps", daemon=True)
        self._thread.start()

    def start(self, spec: SweepSpec) -> str:
        sweep_id = uuid.uuid4().hex[:12]
        with self._lock:
            self._status[sweep_id] = SweepStatus(sweep_id, spec.name, SweepState.QUEUED, 0,
                                                 spec.cell_count)  # fmt: skip
            self._stops[sweep_id] = threading.Event()
        self._queue.put((sweep_id, spec))
        return sweep_id

    def progress(self, sweep_id: str) -> SweepStatus:
        """The status of a sweep of this process, or of one stored before (a restart)."""
        with self._lock:
            status = self._status.get(sweep_id)
        if status is None:
            status = self._stored(sweep_id)
        return status

    def sweeps(self) -> list[SweepStatus]:
        """Every sweep this process knows and every stored one, oldest id first."""
        with self._lock:
            ids = set(self._status)
        out = []
        for sweep_id in sorted(ids | set(self.store.ids())):
            try:
                out.append(self.progress(sweep_id))
            except Exception:  # a stored result this version cannot read any more
                log.warning("stored sweep %s cannot be read", sweep_id, exc_info=True)
        return out

    def _stored(self, sweep_id: str) -> SweepStatus:
        result = self.store.load(sweep_id)  # UnknownNameError for an id it does not hold
        done = sum(c.status.value != "cancelled" for c in result.cells)
        state = SweepState.CANCELLED if result.cancelled else SweepState.FINISHED
        status = SweepStatus(sweep_id, result.spec.name, state, done, len(result.cells))
        with self._lock:
            self._status.setdefault(sweep_id, status)
            self._stops.setdefault(sweep_id, threading.Event())
        return status

    def cancel(self, sweep_id: str) -> None:
        """Pending cells are not run; running ones finish. RuntimeStateError once ended."""
        status = self.progress(sweep_id)
        if status.state.final:
            raise RuntimeStateError(f"sweep {sweep_id} has already ended ({status.state.value})")
        self._stops[sweep_id].set()

    def result(self, sweep_id: str) -> SweepResult | None:
        """The stored result once the sweep has ended, None before."""
        status = self.progress(sweep_id)
        if status.state in (SweepState.QUEUED, SweepState.RUNNING, SweepState.FAILED):
            return None
        return self.store.load(sweep_id)

    def close(self) -> None:
        """Cancel every sweep and wait for the running one's cells to end."""
        for event in list(self._stops.values()):
            event.set()
        self._queue.put(None)
        self._thread.join()

    def _set(self, sweep_id: str, **changes: object) -> None:
        with self._lock:
            status = dataclasses.replace(self._status[sweep_id], **changes)  # type: ignore[arg-type]
            self._status[sweep_id] = status
        if self._publish is not None:
            try:
                self._publish(status)
            except Exception:  # the sweep goes on whatever its observers do
                log.exception("publishing the progress of sweep %s failed", sweep_id)

    def _work(self) -> None:
        while (item := self._queue.get()) is not None:
            sweep_id, spec = item
            stop = self._stops[sweep_id]  # cancelled while queued: every cell is cancelled
            self._set(sweep_id, state=SweepState.RUNNING)

            def progress(p: SweepProgress, sweep_id: str = sweep_id) -> None:
                last = ""
                if p.last is not None:
                    k = p.last.key
                    last = f"{k.robot} {k.variant} {k.stiffness:g} N/m: {p.last.status.value}"
                self._set(sweep_id, done=p.done, last_cell=last)

            try:
                backend = self._backend()
                try:
                    result = run_sweep(spec, backend, progress=progress,
                                       should_stop=stop.is_set, sweep_id=sweep_id)  # fmt: skip
                finally:
                    backend.close()
                self.store.save(result)
            except Exception as exc:  # the service outlives a sweep that cannot run
                log.exception("sweep %s failed", sweep_id)
                self._set(sweep_id, state=SweepState.FAILED, error=f"{type(exc).__name__}: {exc}")
                continue
            state = SweepState.CANCELLED if result.cancelled else SweepState.FINISHED
            self._set(sweep_id, state=state)
