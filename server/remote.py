"""The runtime, its board and its loop as the web process sees them: the control process
(``server/cell_process.py``) runs them; these objects read the shared memory or call over the
pipe, with the same names and meanings as the runtime's own methods."""

from __future__ import annotations

import functools
import threading
from typing import Any

import numpy as np
import pinocchio as pin

from controlcore.robots.description import RobotDescription, load_description
from controlcore.runtime.readers import ActiveView
from controlcore.runtime.run import RunRecord
from controlcore.sensing.tool_gravity import ToolGravity
from controlcore.skills.board import ControllerRequest
from controlcore.skills.document import ProgramDocument
from controlcore.skills.program import MoveToProgram
from controlcore.skills.prototypes import SkillLibrary
from server.cell_process import CellArgs, CellProcess
from server.control_main import SafetyState
from server.loop import LoopStats

STATS_WINDOW = 2000  # ticks the loop's statistics are taken over


class RemoteRuntime:
    """A runtime in its own control process, started here; :meth:`close` ends it."""

    def __init__(self, args: CellArgs) -> None:
        self.process = CellProcess(args)  # raises what building the runtime raised
        self.profile = args.profile
        self.cell_spec = args.cell
        self.dt = args.profile.control_period
        self.tool_gravity = ToolGravity.of(args.profile.tool)
        self.telemetry = self.process.telemetry
        self.board = RemoteBoard(self.process)
        self.loop = RemoteLoop(self.process)
        self._library = args.library
        self._runs_lock = threading.Lock()
        self._runs: dict[str, RunRecord] = {}  # what run_changes reported so far
        self._runs_version = 0

    def close(self) -> None:
        self.process.close()

    @functools.cached_property
    def description(self) -> RobotDescription:
        return load_description(self.profile)

    @property
    def library(self) -> SkillLibrary:
        return self._library

    @library.setter
    def library(self, library: SkillLibrary) -> None:
        if library is not self._library:  # sent once per change of the catalog
            self.process.call("set_library", library)
            self._library = library

    # --- runs ------------------------------------------------------------------------------
    def submit(self, program: MoveToProgram | ProgramDocument) -> RunRecord:
        record: RunRecord = self.process.call("submit", program)
        return record

    def check(self, program: MoveToProgram | ProgramDocument) -> None:
        self.process.call("check_only", program)

    def stop(self, run_id: str, reason: str = "stopped by request") -> None:
        self.process.call("stop", run_id, reason)

    def run(self, run_id: str) -> RunRecord:
        record: RunRecord = self.process.call("run", run_id)
        return record

    def runs(self) -> list[RunRecord]:
        """All records, oldest first (this process's own copies: read, do not change them);
        only those changed since the last call cross the pipe."""
        with self._runs_lock:
            version, changed, ids = self.process.call("run_changes", self._runs_version)
            self._runs_version = version
            self._runs.update((r.id, r) for r in changed)
            self._runs = {run_id: self._runs[run_id] for run_id in ids}
            return list(self._runs.values())

    def signal(self, event: str) -> None:
        self.process.call("signal", event)

    # --- safety ----------------------------------------------------------------------------
    def estop(self, reason: str = "e-stop") -> None:
        """Engaged from the next tick on, through shared memory (no call to wait behind)."""
        self.process.estop(reason)

    def reset_estop(self) -> None:
        self.process.call("reset_estop")

    @property
    def estop_engaged(self) -> bool:
        return bool(self.process.call("estop_engaged"))

    @property
    def safety(self) -> SafetyState:
        state: SafetyState = self.process.call("safety_state")
        return state

    def watch(self, selector: str | None) -> None:
        self.process.call("watch", selector)

    def active_view(self) -> ActiveView | None:
        view: ActiveView | None = self.process.call("active_view")
        return view

    def active_events(self) -> tuple[str, list[dict[str, Any]], list[dict[str, Any]]] | None:
        events: tuple[str, list[dict[str, Any]], list[dict[str, Any]]] | None
        events = self.process.call("active_events")
        return events

    def active_target(self) -> pin.SE3 | None:
        target: pin.SE3 | None = self.process.call("active_target")
        return target

    @property
    def active_run_id(self) -> str | None:
        run_id: str | None = self.process.call("active_run_id")
        return run_id

    @property
    def command_queue_depth(self) -> int:
        return int(self.process.call("command_queue_depth"))

    @property
    def time(self) -> float:
        """Simulated time [s] at the start of the latest tick."""
        return self.process.shared.value("time")


class RemoteBoard:
    """The runtime's board (``controlcore/skills/board.py``), each method a call."""

    def __init__(self, process: CellProcess) -> None:
        self._process = process

    def publish_model_error(self, model: str, error: float) -> None:
        self._process.call("board.publish_model_error", model, error)

    def model_error(self, model: str) -> float:
        return float(self._process.call("board.model_error", model))

    def threshold(self, model: str, initial: float) -> float:
        return float(self._process.call("board.threshold", model, initial))

    def lower_threshold(self, model: str, factor: float | None = None) -> float:
        args = (model,) if factor is None else (model, factor)
        return float(self._process.call("board.lower_threshold", *args))

    def publish_controller(self, name: str, parameters: dict[str, Any]) -> None:
        self._process.call("board.publish_controller", name, parameters)

    def controller(self, name: str) -> dict[str, Any] | None:
        parameters: dict[str, Any] | None = self._process.call("board.controller", name)
        return parameters

    def request(self, request: ControllerRequest) -> None:
        self._process.call("board.request", request)

    def take_requests(self) -> list[ControllerRequest]:
        requests: list[ControllerRequest] = self._process.call("board.take_requests")
        return requests


class RemoteLoop:
    """The control process's paced loop: counters from shared memory, statistics from the
    telemetry's wall-clock stamps (nothing here waits for the process)."""

    def __init__(self, process: CellProcess) -> None:
        self._process = process
        self.period = process.period  # target [s]
        self.buckets = process.buckets  # upper bounds of the period histogram [s]

    @property
    def running(self) -> bool:
        return self._process.alive

    @property
    def ticks(self) -> int:
        return int(self._process.shared.value("ticks"))

    @property
    def overruns(self) -> int:
        return int(self._process.shared.value("overruns"))

    @property
    def errors(self) -> int:
        return int(self._process.shared.value("errors"))

    def histogram(self) -> tuple[list[float], float]:
        """Cumulative period counts per bucket (the last +inf) and the sum of periods [s]."""
        return self._process.shared.histogram()

    def stats(self) -> LoopStats:
        telemetry = self._process.telemetry
        rows, _ = telemetry.since(max(telemetry.count - STATS_WINDOW - 1, 0))
        contiguous = np.diff(rows["seq"]) == 1  # a tare or a gap is no period
        periods = np.diff(rows["wall"])[contiguous] * 1e3
        if periods.size == 0:
            periods = np.zeros(1)
        ticks = rows["tick_us"]
        return LoopStats(
            running=self.running,
            ticks=self.ticks,
            period_target_ms=self.period * 1e3,
            period_p50_ms=float(np.percentile(periods, 50)),
            period_p99_ms=float(np.percentile(periods, 99)),
            period_max_ms=float(periods.max()),
            tick_p99_us=float(np.percentile(ticks, 99)) if ticks.size else 0.0,
            overruns=self.overruns,
            errors=self.errors,
        )
