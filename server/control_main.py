"""What runs in a control process (see ``server/cell_process.py``): the runtime, its paced
loop, and the main thread answering the web process's calls between ticks."""

from __future__ import annotations

import gc
import logging
import multiprocessing.connection
import os
import signal
import sys
import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from controlcore.errors import TaskbenchError
from controlcore.runtime.runtime import Runtime
from controlcore.runtime.safety import SafetyConfig, SafetyEvent
from controlcore.skills.prototypes import SkillLibrary
from server.logs import configure_logging
from server.loop import ControlLoop
from server.shared_state import SharedState

if TYPE_CHECKING:
    from server.cell_process import CellArgs

log = logging.getLogger(__name__)

SWITCH_INTERVAL = 1e-4  # [s] the call-answering thread gives the GIL back this soon
PARENT_CHECK_TICKS = 250  # the web process is looked for this often


def serve(
    conn: multiprocessing.connection.Connection, args: CellArgs, telemetry: Any,
    counters: Any, reason: Any, buckets: tuple[float, ...], parent: int,
) -> None:  # fmt: skip
    """The control process's main: build, report ready (or the error), answer calls until the
    web process closes the pipe or is gone."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # the web process ends it, after its own work
    sys.setswitchinterval(SWITCH_INTERVAL)
    configure_logging(args.log_format)
    try:
        runtime = Runtime(
            args.profile, args.cell, args.telemetry_capacity, args.library,
            telemetry_buffer=memoryview(telemetry),
        )  # fmt: skip
    except Exception as exc:
        conn.send((0, "error", _sendable(exc)))
        return
    gc.collect()  # what the process has now lives as long as it does: out of the collector's
    gc.freeze()  # full passes, which would stall the loop for milliseconds
    loop = ControlLoop(runtime, args.realtime_factor, priority=args.priority)
    loop.on_period = _TickHook(SharedState(counters, reason, buckets), loop, runtime, parent)
    loop.start()
    try:
        while runtime.telemetry.count == 0 and loop.errors == 0:  # ready once a tick is out
            time.sleep(0.001)
        if loop.errors:
            conn.send((0, "error", RuntimeError("the first control tick failed (see the log)")))
            return
        conn.send((0, "ok", None))
        _answer_calls(conn, _Calls(runtime))
    finally:
        loop.stop()


class _TickHook:
    """Called by the loop thread before every tick: the shared counters, a requested e-stop
    (it holds from this tick on), and whether the web process still exists."""

    def __init__(self, shared: SharedState, loop: ControlLoop, runtime: Runtime, parent: int):
        self.shared = shared
        self.loop = loop
        self.runtime = runtime
        self.parent = parent

    def __call__(self, period: float) -> None:
        loop, runtime = self.loop, self.runtime
        self.shared.record(period, loop.ticks, loop.overruns, loop.errors, runtime.time)
        reason = self.shared.estop_request()
        if reason is not None:
            runtime.estop(reason)
            self.shared.estop_taken()
        if loop.ticks % PARENT_CHECK_TICKS == 0 and not _exists(self.parent):
            log.error("the web process %d is gone; the control process ends", self.parent)
            os._exit(1)  # also when the call-answering thread is stuck


def _exists(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _answer_calls(conn: multiprocessing.connection.Connection, calls: _Calls) -> None:
    while True:
        try:
            request = conn.recv()
        except (EOFError, OSError):  # the web process is gone
            return
        except Exception:  # a request that does not unpickle here
            log.exception("a call could not be read")
            continue
        if request is None:
            return
        number, method, args = request
        try:
            reply = (number, "ok", calls.call(method, args))
        except Exception as exc:
            reply = (number, "error", _sendable(exc))
        try:
            conn.send(reply)
        except (EOFError, OSError):
            return
        except Exception as exc:  # the result did not pickle
            failure = RuntimeError(f"{method}: the answer cannot be sent ({exc})")
            try:
                conn.send((number, "error", failure))
            except (EOFError, OSError):
                return


def _sendable(exc: Exception) -> Exception:
    """``exc`` if it is one of ours or a builtin (they pickle whole), else its message."""
    if isinstance(exc, TaskbenchError) or type(exc).__module__ == "builtins":
        return exc
    log.error("control process call failed", exc_info=exc)
    return RuntimeError(f"{type(exc).__name__}: {exc}")


class _Calls:
    """What the web process may call, by name: nothing else is reachable over the pipe."""

    RUNTIME = frozenset({
        "submit", "check_only", "stop", "run", "run_changes", "signal", "reset_estop",
        "watch", "active_view", "active_events", "active_target", "active_run_id",
        "estop_engaged", "command_queue_depth",
        "safety_state", "set_library",
    })  # fmt: skip
    BOARD = frozenset({
        "publish_model_error", "model_error", "threshold", "lower_threshold",
        "publish_controller", "controller", "take_requests", "request",
    })  # fmt: skip

    def __init__(self, runtime: Runtime) -> None:
        self.runtime = runtime

    def call(self, method: str, args: tuple[Any, ...]) -> Any:
        if method.startswith("board."):
            name = method.removeprefix("board.")
            if name in self.BOARD:
                return getattr(self.runtime.board, name)(*args)
        elif method in self.RUNTIME:
            handler = getattr(self, method, None)
            if handler is not None:
                return handler(*args)
            value = getattr(self.runtime, method)
            return value(*args) if callable(value) else value
        raise ValueError(f"{method!r} cannot be called in the control process")

    def check_only(self, program: Any) -> None:
        self.runtime.check(program)  # raises ProgramError naming the field

    def set_library(self, library: SkillLibrary) -> None:
        self.runtime.library = library

    def safety_state(self) -> SafetyState:
        safety = self.runtime.safety
        return SafetyState(
            estop_reason=safety.estop_reason, force_limit=safety.force_limit,
            torque_limit=safety.torque_limit, config=safety.config,
            workspace_min=safety.workspace_min.tolist(),
            workspace_max=safety.workspace_max.tolist(), events=safety.events(),
        )  # fmt: skip


@dataclass(frozen=True)
class SafetyState:
    """The safety layer's limits and the faults it reported, as read at one moment."""

    estop_reason: str | None
    force_limit: float
    torque_limit: float
    config: SafetyConfig
    workspace_min: list[float]
    workspace_max: list[float]
    events: list[SafetyEvent]
