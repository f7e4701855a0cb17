"""A synthesis service: every job runs ``synthesize`` in its own worker process (spawn context,
never in the caller's thread), reports its bisection steps, can be cancelled, has a time limit,
and stores its result in a ControllerStore.

Job states: queued -> running -> succeeded | failed | cancelled. A watcher thread in the caller's
process starts queued jobs (at most ``max_workers`` at once), collects progress and results,
and ends a worker that overruns its time limit by more than ``grace`` seconds (a solve in
progress cannot be interrupted; cancellation and the soft time limit act between steps).
"""

from __future__ import annotations

import multiprocessing as mp
import os
import queue
import threading
import time
import traceback
import uuid
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from multiprocessing.process import BaseProcess
from typing import Any

from controlcore.errors import (
    SynthesisCancelledError,
    SynthesisError,
    SynthesisInputError,
    UnknownNameError,
)
from controlcore.identification.modal import ModalModel
from controlcore.synthesis.bisection import BisectionStep
from controlcore.synthesis.plant import PositionPlant, plant_from_modal
from controlcore.synthesis.result import SynthesisResult
from controlcore.synthesis.store import ControllerStore


@dataclass(frozen=True)
class SynthesisRequest:
    plant: PositionPlant
    u_max: float  # [m/s]
    x0_box: tuple[float, ...]
    rho: float  # [1/s]
    theta_max: float  # [1/s]
    control_rate_hz: float
    time_limit: float | None = 30.0  # [s], soft inside the worker, hard at + grace
    tolerance: float = 0.1

    @staticmethod
    def for_model(
        model: ModalModel, u_max: float, x0_box: Sequence[float], rho: float, theta_max: float,
        control_rate_hz: float, time_limit: float | None = 30.0,
    ) -> SynthesisRequest:  # fmt: skip
        """The request for the position plant of an identified velocity model; ``x0_box`` is
        cut to the plant's states. SynthesisInputError at ``x0_box`` if it has fewer."""
        plant = plant_from_modal(model)
        need = plant.order
        if need > len(x0_box):
            raise SynthesisInputError("x0_box", f"the position plant has {need} states: give "
                                      f"{need} values")  # fmt: skip
        return SynthesisRequest(plant, u_max, tuple(x0_box[:need]), rho, theta_max,
                                control_rate_hz, time_limit)  # fmt: skip


@dataclass(frozen=True)
class JobStatus:
    job_id: str
    state: str  # queued, running, succeeded, failed or cancelled
    progress: tuple[dict[str, Any], ...] = ()  # the bisection steps so far (BisectionStep fields)
    error: str | None = None
    controller_id: str | None = None  # set when succeeded
    pid: int | None = None  # the worker process
    submitted: float = 0.0  # time.time()
    finished: float | None = None

    @property
    def done(self) -> bool:
        return self.state in ("succeeded", "failed", "cancelled")


@dataclass
class _Job:
    request: SynthesisRequest
    controller_id: str | None
    status: JobStatus
    messages: Any = None  # multiprocessing queue
    cancel: Any = None  # multiprocessing event
    process: BaseProcess | None = None
    started: float = 0.0
    cancel_requested: float | None = None
    log: list[dict[str, Any]] = field(default_factory=list)


def _worker(request: SynthesisRequest, messages: Any, cancel: Any) -> None:
    """Runs in the worker process."""
    from controlcore.synthesis.synthesize import synthesize

    messages.put(("started", os.getpid()))

    def progress(step: BisectionStep) -> None:
        messages.put(("step", step.__dict__.copy()))

    try:
        result = synthesize(request.plant, request.u_max, request.x0_box, request.rho,
                            request.theta_max, request.control_rate_hz,
                            tolerance=request.tolerance, time_limit=request.time_limit,
                            progress=progress, cancel=cancel.is_set)  # fmt: skip
        messages.put(("result", result.to_dict()))
    except SynthesisCancelledError as exc:
        messages.put(("cancelled" if cancel.is_set() else "failed", str(exc)))
    except SynthesisError as exc:
        messages.put(("failed", f"{type(exc).__name__}: {exc}"))
    except Exception:  # an unexpected fault is reported with its trace, never lost
        messages.put(("failed", traceback.format_exc(limit=5)))


class SynthesisService:
    """store: where results go; max_workers: concurrent worker processes; grace [s]: how long a
    worker may overrun its time limit (or a cancel request) before it is terminated."""

    def __init__(self, store: ControllerStore, *, max_workers: int = 1, grace: float = 5.0,
                 poll: float = 0.05) -> None:  # fmt: skip
        if max_workers < 1:
            raise ValueError(f"max_workers must be >= 1, got {max_workers}")
        self.store = store
        self.max_workers = max_workers
        self.grace = grace
        self._ctx = mp.get_context("spawn")
        self._jobs: dict[str, _Job] = {}
        self._lock = threading.Lock()
        self._stop = threading.Event()
        self._watcher = threading.Thread(target=self._watch, args=(poll,), daemon=True,
                                         name="synthesis-watcher")  # fmt: skip
        self._watcher.start()

    def submit(self, request: SynthesisRequest, controller_id: str | None = None) -> str:
        job_id = uuid.uuid4().hex[:12]
        with self._lock:
            status = JobStatus(job_id, "queued", submitted=time.time())
            self._jobs[job_id] = _Job(request, controller_id, status)
        return job_id

    def status(self, job_id: str) -> JobStatus:
        with self._lock:
            job = self._jobs.get(job_id)
            if job is None:
                raise UnknownNameError("synthesis job", job_id, sorted(self._jobs))
            return replace(job.status, progress=tuple(job.log))

    def jobs(self) -> list[JobStatus]:
        with self._lock:
            ids = list(self._jobs)
        return [self.status(j) for j in ids]

    def cancel(self, job_id: str) -> JobStatus:
        """Ask a job to stop: a queued job is cancelled at once, a running one between
        bisection steps (terminated after ``grace`` s otherwise)."""
        with self._lock:
            job = self._jobs.get(job_id)
            if job is None:
                raise UnknownNameError("synthesis job", job_id, sorted(self._jobs))
            if job.status.state == "queued":
                self._finish(job, "cancelled", "cancelled before it started")
            elif job.status.state == "running" and job.cancel_requested is None:
                job.cancel.set()
                job.cancel_requested = time.monotonic()
        return self.status(job_id)

    def wait(self, job_id: str, timeout: float | None = None) -> JobStatus:
        """Block until the job is done or ``timeout`` [s] passed; returns its status."""
        end = None if timeout is None else time.monotonic() + timeout
        while True:
            st = self.status(job_id)
            if st.done or (end is not None and time.monotonic() >= end):
                return st
            time.sleep(0.02)

    def close(self) -> None:
        """Stop the watcher and end the running workers (their jobs become cancelled)."""
        self._stop.set()
        self._watcher.join(timeout=5.0)
        with self._lock:
            for job in self._jobs.values():
                if job.status.state == "running":
                    self._terminate(job)
                    self._finish(job, "cancelled", "service closed")
                elif job.status.state == "queued":
                    self._finish(job, "cancelled", "service closed")

    def __enter__(self) -> SynthesisService:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- watcher side (holds the lock) ---

    def _finish(
        self, job: _Job, state: str, error: str | None = None, cid: str | None = None
    ) -> None:
        job.status = replace(job.status, state=state, error=error, controller_id=cid,
                             finished=time.time())  # fmt: skip

    def _watch(self, poll: float) -> None:
        while not self._stop.wait(poll):
            with self._lock:
                for job in self._jobs.values():
                    if job.status.state == "running":
                        self._service(job)
                running = sum(j.status.state == "running" for j in self._jobs.values())
                for job in self._jobs.values():
                    if running >= self.max_workers:
                        break
                    if job.status.state == "queued":
                        self._start(job)
                        running += 1

    def _start(self, job: _Job) -> None:
        job.messages = self._ctx.Queue()
        job.cancel = self._ctx.Event()
        args = (job.request, job.messages, job.cancel)
        job.process = self._ctx.Process(target=_worker, args=args, daemon=True)
        job.process.start()
        job.started = time.monotonic()
        job.status = replace(job.status, state="running", pid=job.process.pid)

    @staticmethod
    def _terminate(job: _Job) -> None:
        if job.process is not None:
            job.process.terminate()
            job.process.join(timeout=5.0)

    def _service(self, job: _Job) -> None:
        assert job.process is not None  # a running job was started
        while True:
            try:
                kind, payload = job.messages.get_nowait()
            except queue.Empty:
                break
            if kind == "started":
                job.status = replace(job.status, pid=int(payload))
            elif kind == "step":
                job.log.append(payload)
            elif kind == "result":
                cid = self.store.save(SynthesisResult.from_dict(payload), job.controller_id)
                self._finish(job, "succeeded", cid=cid)
            else:  # failed / cancelled
                self._finish(job, kind, str(payload))
            if job.status.done:
                job.process.join(timeout=5.0)
                return
        now = time.monotonic()
        limit = job.request.time_limit
        if job.cancel_requested is not None and now - job.cancel_requested > self.grace:
            self._terminate(job)
            self._finish(job, "cancelled", "cancelled (worker terminated)")
        elif limit is not None and now - job.started > limit + self.grace:
            self._terminate(job)
            self._finish(job, "failed", f"time limit of {limit} s exceeded (worker terminated)")
        elif not job.process.is_alive() and job.messages.empty():
            self._finish(job, "failed", f"worker exited with code {job.process.exitcode}")
