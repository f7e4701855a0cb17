"""The thread that paces the runtime's control tick to wall clock."""

from __future__ import annotations

import logging
import os
import threading
import time
from collections.abc import Callable

from pydantic import BaseModel, ConfigDict

from controlcore.runtime.runtime import Runtime

log = logging.getLogger(__name__)


class LoopStats(BaseModel):
    """Timing of the paced control loop over its latest ticks."""

    model_config = ConfigDict(frozen=True)

    running: bool
    ticks: int
    period_target_ms: float
    period_p50_ms: float
    period_p99_ms: float
    period_max_ms: float
    tick_p99_us: float
    overruns: int  # ticks that started more than one period late (the loop then resynchronizes)
    errors: int


class ControlLoop:
    """Runs ``runtime.step()`` every ``control_period / realtime_factor`` seconds of wall clock.

    The next deadline advances by one period per tick (no drift); when a tick starts more than
    a full period late the loop counts an overrun and restarts its schedule from now rather
    than bursting to catch up.
    """

    def __init__(
        self,
        runtime: Runtime,
        realtime_factor: float = 1.0,
        on_period: Callable[[float], None] | None = None,
        priority: int | None = None,
    ) -> None:
        """``on_period(seconds)`` is called from the loop thread with every measured period
        (it must be quick: the metrics histogram). ``priority`` (1-99) runs the thread under
        the real-time SCHED_FIFO policy (Linux, needs CAP_SYS_NICE), so other processes on a
        busy machine cannot delay its wake-ups; without it the thread is an ordinary one."""
        if realtime_factor <= 0.0:
            raise ValueError(f"realtime_factor must be > 0, got {realtime_factor}")
        self.runtime = runtime
        self.period = runtime.dt / realtime_factor
        # paced like the robot itself: a stall of the loop is a stale command (the command
        # watchdog applies); faster than real time the simulated robot waits for the loop
        self.wall_clock = realtime_factor <= 1.0
        self.on_period = on_period
        self.priority = priority
        self._ticks = 0
        self._overruns = 0
        self._errors = 0
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="taskbench-control", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self, timeout: float = 2.0) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout)

    @property
    def running(self) -> bool:
        return self._thread.is_alive()

    @property
    def ticks(self) -> int:
        return self._ticks

    @property
    def overruns(self) -> int:
        return self._overruns

    @property
    def errors(self) -> int:
        return self._errors

    def _set_priority(self) -> None:
        if self.priority is None:
            return
        try:
            os.sched_setscheduler(0, os.SCHED_FIFO, os.sched_param(self.priority))
        except (AttributeError, OSError) as exc:  # not Linux, or not permitted
            log.warning("control thread keeps the normal scheduling policy: %s", exc)

    def _run(self) -> None:
        self._set_priority()
        period = self.period
        next_deadline = time.perf_counter()
        last_start: float | None = None
        while not self._stop.is_set():
            now = time.perf_counter()
            wait = next_deadline - now
            if wait > 0.0:
                time.sleep(wait)
                now = time.perf_counter()
            elif -wait > period:
                self._overruns += 1
                next_deadline = now
            if last_start is not None:
                gap = now - last_start
                if self.on_period is not None:
                    self.on_period(gap)
                if gap > 2.0 * period and self.wall_clock:  # a robot ran on stale commands
                    self.runtime.report_stall(gap)
            last_start = now
            try:
                self.runtime.step()
            except Exception:  # keep the loop alive; the run is failed with the reason
                self._errors += 1
                log.exception("control tick failed")
                try:
                    self.runtime.fault("internal error in the control tick (see the server log)")
                except Exception:
                    log.exception("failing the run after a tick error failed too")
            self._ticks += 1
            next_deadline += period
