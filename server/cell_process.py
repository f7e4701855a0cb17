"""The control process: the runtime and its paced loop, away from the web server's interpreter.

The web server's threads (requests, streams, the 3D view, tuning) would otherwise hold the GIL
the control tick needs, and the loop would wait for them. So each cell runs in a process of its
own (``server/control_main.py``), forked from a server process that has the numerical modules
loaded. It shares memory with the web process: the telemetry ring (read as it would be in one
process), the loop's counters and period histogram, and the e-stop latch, which therefore
needs neither the pipe nor its lock. Everything else is a call over a pipe, answered between
ticks by the process's main thread: submit, stop, the records of the runs, the board, the
active run's state.

The process ends when the web process closes the pipe, and by itself when the web process is
gone. As with every start method but a bare fork, the child imports the starting program's
main script: a script that starts the server must keep its work under
``if __name__ == "__main__"``.
"""

from __future__ import annotations

import contextlib
import itertools
import logging
import multiprocessing
import os
import threading
import time
from dataclasses import dataclass
from typing import Any, Literal

from controlcore.errors import TaskbenchError
from controlcore.robots.profile import RobotProfile
from controlcore.runtime.telemetry import TelemetryRing
from controlcore.sim.scene import CellSpec
from controlcore.skills.prototypes import SkillLibrary
from server.control_main import serve
from server.shared_state import REASON_BYTES, SharedState, period_buckets

log = logging.getLogger(__name__)

START_TIMEOUT = 120.0  # [s] for the process to build its runtime
CALL_TIMEOUT = 30.0  # [s] for one answer
ESTOP_TIMEOUT = 1.0  # [s] for the control thread to take an e-stop
PRELOAD = ["server.control_main"]  # imported once, by the fork server (with the runtime)


class ControlProcessError(TaskbenchError):
    """The control process does not answer: it failed to start, it ended, or it is stuck
    (the API answers 503)."""


@dataclass(frozen=True)
class CellArgs:
    """What the control process builds its runtime and loop from."""

    profile: RobotProfile
    cell: CellSpec
    library: SkillLibrary
    realtime_factor: float
    priority: int | None
    log_format: Literal["text", "json"] = "text"
    telemetry_capacity: int = 8192


class CellProcess:
    """One control process, from the web process's side: start it, call it, close it.

    Calls are serialized (one in flight, from any thread) and numbered, so an answer that
    comes after its caller gave up is recognized and dropped; each takes well under a
    millisecond unless the process is busy with a tick.
    """

    def __init__(self, args: CellArgs) -> None:
        context = multiprocessing.get_context("forkserver")
        context.set_forkserver_preload(PRELOAD)
        nq = len(args.profile.home)
        self.period = args.profile.control_period / args.realtime_factor
        self.buckets = period_buckets(self.period)
        telemetry = context.RawArray("B", TelemetryRing.nbytes(nq, args.telemetry_capacity))
        counters = context.RawArray("d", SharedState.size(self.buckets))
        reason = context.RawArray("B", REASON_BYTES)
        self.telemetry = TelemetryRing(nq, args.telemetry_capacity, memoryview(telemetry))
        self.shared = SharedState(counters, reason, self.buckets)
        self._conn, child = context.Pipe()
        self._lock = threading.Lock()
        self._estop_lock = threading.Lock()
        self._numbers = itertools.count(1)
        self._process = context.Process(
            target=serve,
            args=(child, args, telemetry, counters, reason, self.buckets, os.getpid()),
            name=f"taskbench-cell-{args.profile.name}", daemon=True,
        )  # fmt: skip
        self._process.start()
        child.close()
        try:
            self._answer(0, START_TIMEOUT)  # raises what building the runtime raised
        except BaseException:
            self.close()
            raise

    @property
    def alive(self) -> bool:
        return self._process.is_alive()

    @property
    def pid(self) -> int | None:
        return self._process.pid

    def call(self, method: str, *args: Any) -> Any:
        """``method`` of the runtime (or ``board.<name>``) with ``args``, in the control
        process; its result or its exception."""
        with self._lock:
            number = next(self._numbers)
            try:
                self._conn.send((number, method, args))
            except (OSError, ValueError) as exc:
                raise ControlProcessError(f"the control process has ended ({exc})") from None
            return self._answer(number, CALL_TIMEOUT)

    def estop(self, reason: str) -> None:
        """Engage the e-stop through shared memory: it holds from the control thread's next
        tick; ControlProcessError if the thread does not take it within a second."""
        with self._estop_lock:
            if not self.alive or not self.shared.request_estop(reason, ESTOP_TIMEOUT):
                raise ControlProcessError(
                    f"the control loop did not take the e-stop within {ESTOP_TIMEOUT} s"
                )

    def _answer(self, number: int, timeout: float) -> Any:
        deadline = time.monotonic() + timeout
        while True:
            try:
                if not self._conn.poll(max(deadline - time.monotonic(), 0.0)):
                    raise ControlProcessError(
                        f"the control process did not answer within {timeout:.0f} s"
                    )
                answered, outcome, value = self._conn.recv()
            except (EOFError, OSError) as exc:
                code = self._process.exitcode
                raise ControlProcessError(
                    f"the control process has ended (exit code {code})"
                ) from exc
            if answered == number:
                break
            log.warning("dropped a late answer of the control process (call %d)", answered)
        if outcome == "error":
            raise value
        return value

    def close(self, timeout: float = 5.0) -> None:
        """Stop the loop and end the process (the robot is held still as it goes); a call
        still in flight gets ControlProcessError."""
        if self._lock.acquire(timeout=timeout):
            try:
                with contextlib.suppress(OSError, ValueError):  # already gone
                    self._conn.send(None)
            finally:
                self._lock.release()
        self._conn.close()
        self._process.join(timeout)
        if self._process.is_alive():
            log.warning("the control process did not end in %.0f s; killing it", timeout)
            self._process.kill()
            self._process.join(timeout)
