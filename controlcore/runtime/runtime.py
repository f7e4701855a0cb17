"""The runtime: owns the cell, the kinematics, the solver and the active run; one ``step()`` is
one control tick.

It has no thread of its own. Callers from other threads use :meth:`submit` and :meth:`stop`,
which only enqueue commands; the tick applies them at its start. Unpaced callers (tests,
benchmarks, batch runs) call :meth:`step` in a loop; the server paces it to wall clock.
"""

from __future__ import annotations

import dataclasses
import logging
import math
import queue
import time
import uuid
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np

from controlcore.errors import RuntimeStateError
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.resolver import Resolution, TaskSpaceResolver
from controlcore.itasc.task import Task
from controlcore.robots.description import load_description
from controlcore.robots.kinematics import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.robots.profile import RobotProfile, load_profile
from controlcore.runtime.readers import ActiveRunReaders, _Active
from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.runtime.run_book import RunBook
from controlcore.runtime.safety import Fault, FaultKind, SafetyConfig, SafetyEvent, SafetyMonitor
from controlcore.runtime.startup import tare, warm_up
from controlcore.runtime.telemetry import Sample, TelemetryRing
from controlcore.sensing.tool_gravity import ToolGravity
from controlcore.sim.cell import Measurement, SimCell
from controlcore.sim.scene import CellSpec, cell_frames
from controlcore.skills.board import Board
from controlcore.skills.document import ProgramDocument
from controlcore.skills.executor import ProgramExecutor
from controlcore.skills.move_to import MoveToSkill
from controlcore.skills.plan import ProgramPlan, plan_program
from controlcore.skills.program import MoveToProgram, check_program
from controlcore.skills.prototypes import SkillLibrary
from controlcore.skills.skill import SkillStatus, TickContext

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class _Start:
    run_id: str
    program: MoveToProgram | ProgramPlan


@dataclass(frozen=True)
class _Signal:
    event: str


@dataclass(frozen=True)
class _Stop:
    run_id: str
    reason: str


def _non_finite(levels: Sequence[Sequence[Task]]) -> Fault:
    """The fault of a non-finite joint velocity: the constraint that commanded a NaN or inf
    rate (which always makes the velocity non-finite), else the solver."""
    for level in levels:
        for task in level:
            if not math.isfinite(float(task.rate.sum())):
                return Fault(FaultKind.NON_FINITE, f"constraint {task.name} commanded "
                             f"{task.rate.tolist()}")  # fmt: skip
    return Fault(FaultKind.NON_FINITE, "the solver produced a non-finite joint velocity")


class Runtime(ActiveRunReaders):
    def __init__(
        self,
        profile: RobotProfile | str,
        cell: CellSpec | None = None,
        telemetry_capacity: int = 8192,
        library: SkillLibrary | None = None,
        safety: SafetyConfig | None = None,
        telemetry_buffer: memoryview | None = None,
    ) -> None:
        """``telemetry_buffer``: memory for the telemetry ring (see :class:`TelemetryRing`),
        e.g. shared with the processes that read it."""
        self.profile = load_profile(profile) if isinstance(profile, str) else profile
        self.description = load_description(self.profile)
        self.cell_spec = cell or CellSpec()
        self.kinematics = RobotKinematics(self.description, self.profile)
        self.cell = SimCell(self.profile, self.description, self.cell_spec)
        self.resolver = TaskSpaceResolver(
            self.kinematics,
            np.asarray(self.profile.joint_velocity_limits, dtype=float),
            TCP_FRAME,
            self.profile.max_tool_speed,
        )
        self.frames = FrameRegistry(cell_frames(self.cell_spec))
        self.library = library if library is not None else SkillLibrary.load()
        self.tool_gravity = ToolGravity.of(self.profile.tool)  # skills see the contact wrench
        self.ft_bias = np.zeros(6)  # sensor offset, removed from every reading [N, N m]
        warm_up(
            self.kinematics,
            np.asarray(self.profile.home, dtype=float),
            self.frames,
            self.resolver,
            self.tool_gravity,
        )  # the first tick of a run does not wait
        self.telemetry = TelemetryRing(self.kinematics.nq, telemetry_capacity, telemetry_buffer)
        self.dt = self.profile.control_period
        self._commands: queue.SimpleQueue[_Start | _Stop | _Signal] = queue.SimpleQueue()
        self._book = RunBook()
        self._pending: deque[_Start] = deque()
        self._active: _Active | None = None
        self._measurement: Measurement = self.cell.reset(np.asarray(self.profile.home, dtype=float))
        self._seq = 0
        self._zero = np.zeros(self.kinematics.nv)
        self.safety = SafetyMonitor(
            safety or SafetyConfig(), self.profile, self.kinematics.lower,
            self.kinematics.upper, self.cell_spec.table.top_height,
            list(self.cell.cell_model.joint_names),
        )  # fmt: skip
        self._idle_fault: Fault | None = None  # reported once while no run is active
        self._watch: str | None = None  # see watch()
        self.board = Board()  # shared with the hosts of the runs (identification, synthesis)
        self.tare()  # the robot zeroes its F/T sensor at start

    def tare(self, seconds: float = 0.1) -> None:
        """Zero the F/T sensor: hold still for ``seconds`` of simulated time in free space
        (control thread only; the telemetry does not record these cycles)."""
        cycles = round(seconds / self.dt)
        self._measurement, self.ft_bias = tare(self.cell, self.kinematics, self.tool_gravity,
                                               cycles)  # fmt: skip

    # --- called from any thread -------------------------------------------------------------
    def submit(self, program: MoveToProgram | ProgramDocument) -> RunRecord:
        """Validate ``program`` against this robot and cell and queue it; returns its record.

        Raises ProgramError (naming the field) before anything is queued, RuntimeStateError
        while the e-stop is engaged.
        """
        self._refuse_if_estopped()
        plan = self.check(program)
        record = RunRecord(
            uuid.uuid4().hex[:12], program.model_dump(mode="json"), self.profile.name
        )
        self._book.add(record)
        self._commands.put(_Start(record.id, plan))
        return dataclasses.replace(record)

    def check(self, program: MoveToProgram | ProgramDocument) -> MoveToProgram | ProgramPlan:
        """Validate ``program`` against this robot, cell and library without running it;
        returns what a run would execute. Raises ProgramError naming the field."""
        if isinstance(program, ProgramDocument):
            return plan_program(program, self.library, self.frames.names())
        check_program(program, self.profile, self.cell_spec)
        return program

    def stop(self, run_id: str, reason: str = "stopped by request") -> None:
        """Request a stop; it takes effect at the next tick. Raises RuntimeStateError for a
        run that has already ended."""
        self._book.ensure_open(run_id)
        self._commands.put(_Stop(run_id, reason))

    def run(self, run_id: str) -> RunRecord:
        """A copy of the run's record (any thread)."""
        return self._book.copy(run_id)

    def runs(self) -> list[RunRecord]:
        return self._book.copies()

    def run_changes(self, since: int) -> tuple[int, list[RunRecord], list[str]]:
        """The records changed after version ``since`` (see :meth:`RunBook.changes`)."""
        return self._book.changes(since)

    def signal(self, event: str) -> None:
        """Raise an external event for the active program (any thread)."""
        self._commands.put(_Signal(event))

    def fault(self, reason: str) -> None:
        """Fail the active run with ``reason`` and command standstill (control thread only)."""
        self._finish(RunStatus.FAILED, reason)

    def estop(self, reason: str = "e-stop") -> None:
        """Engage the e-stop (any thread, any state): from the next tick the robot stands
        still, the active run faults, queued runs are cancelled and new ones are refused
        until :meth:`reset_estop`."""
        self.safety.engage(reason)

    def reset_estop(self) -> None:
        """Release the e-stop; RuntimeStateError if it is not engaged."""
        if not self.safety.release():
            raise RuntimeStateError("the e-stop is not engaged")

    @property
    def estop_engaged(self) -> bool:
        return self.safety.estop_reason is not None

    def safety_events(self, since: float = -math.inf) -> list[SafetyEvent]:
        """Faults after simulated time ``since``, oldest first (any thread)."""
        return self.safety.events(since)

    def report_stall(self, seconds: float) -> None:
        """The caller could not run the tick for ``seconds`` of wall clock (control thread):
        the robot would have run on stale commands, so the active run faults past the
        watchdog (idle, the robot holds still: nothing to fault)."""
        cycles = seconds / self.dt
        if self._active is not None and cycles >= self.safety.config.watchdog_cycles:
            self._fault(
                Fault(FaultKind.COMMAND_STALE, f"no new command for {seconds * 1e3:.0f} ms "
                                               f"({cycles:.0f} cycles)"),
            )  # fmt: skip

    def _refuse_if_estopped(self) -> None:
        reason = self.safety.estop_reason
        if reason is not None:
            raise RuntimeStateError(f"the e-stop is engaged ({reason}); reset it first")

    def watch(self, selector: str | None) -> None:
        """Mark telemetry samples while a skill is active (any thread): ``selector`` is a
        skill name (any node of that skill) or a node path prefix (``program.root...``);
        ``"*"`` marks every tick of every run, ``None`` none."""
        self._watch = selector

    @property
    def command_queue_depth(self) -> int:
        """Commands submitted but not yet taken by the control tick (approximate)."""
        return self._commands.qsize()

    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return self.cell.time

    # --- the control tick (one thread only) ----------------------------------------------------
    def step(self) -> None:
        started, wall = time.perf_counter(), time.time()
        self._apply_commands()
        m = self._measurement
        kin = self.kinematics
        kin.update(m.q)
        tared = m.wrench - self.ft_bias
        contact = self.tool_gravity.contact(tared, kin.placement(SENSOR_FRAME)[1])
        fault = self.safety.check(m.t, m.q, contact, kin.placement(TCP_FRAME)[0])
        if fault is None:
            self._idle_fault = None
            resolution = self._run_tick(m._replace(wrench=contact))
        else:
            self._fault(fault)
            resolution = None
        if resolution is None:
            qd, scale, residual, damping = self._zero, 1.0, 0.0, 0.0
        else:
            qd, scale = resolution.qd, resolution.scale
            residual = resolution.report.top_residual
            damping = resolution.report.max_damping
        q_true, deflection = self.cell.true_q(), self.cell.plate_deflection()
        self._measurement = self.cell.step(qd)
        tcp_position, tcp_rotation = kin.placement(TCP_FRAME)
        jacobian = kin.jacobian(TCP_FRAME)
        self._seq += 1
        self.telemetry.append(
            Sample(
                self._seq, m.t, wall, (time.perf_counter() - started) * 1e6, m.q, m.qd,
                q_true, qd, tcp_position, tcp_rotation, tared,
                scale, residual, damping, deflection, jacobian @ qd, jacobian @ m.qd,
                self._watched(),
            )
        )  # fmt: skip

    def run_until_finished(self, run_id: str, max_time: float = 60.0) -> RunRecord:
        """Step unpaced until the run ends or ``max_time`` simulated seconds have passed."""
        record = self.run(run_id)  # raises for an unknown id
        end = self.time + max_time
        live = self._book.live(run_id)  # only this thread changes its status
        while self.time < end and not live.status.final:
            self.step()
        return self.run(record.id)

    def _run_tick(self, m: Measurement) -> Resolution | None:
        active = self._active
        if active is None and self._pending:
            active = self._begin(self._pending.popleft(), m)
        if active is None:
            return None
        ctx = TickContext(m.t - active.t0, self.dt, m, self.kinematics, self.board)
        result = active.skill.tick(ctx)
        if result.status is not SkillStatus.RUNNING:
            final = (
                RunStatus.SUCCEEDED if result.status is SkillStatus.SUCCEEDED else RunStatus.FAILED
            )
            self._finish(final, result.reason)
            return None
        resolution = self.resolver.resolve(result.levels, m.q)
        if not math.isfinite(float(resolution.qd @ resolution.qd)):  # a NaN or inf anywhere
            self._fault(_non_finite(result.levels))
            return None
        active.resolution = resolution
        return resolution

    def _begin(self, start: _Start, m: Measurement) -> _Active | None:
        record = self._book.live(start.run_id)
        if record.status is not RunStatus.QUEUED:
            return None
        try:
            program = start.program
            skill: MoveToSkill | ProgramExecutor = (
                ProgramExecutor(program, self.frames)
                if isinstance(program, ProgramPlan)
                else MoveToSkill(program, self.frames)
            )
            skill.enter(TickContext(0.0, self.dt, m, self.kinematics, self.board))
        except Exception as exc:  # a run that cannot start fails; the loop goes on
            log.exception("run %s could not start", record.id)
            self._refuse(record, RunStatus.FAILED, f"could not start: {exc}")
            return None
        self._book.change(record, status=RunStatus.RUNNING, started_at=m.t)
        self._active = _Active(record, skill, m.t)
        return self._active

    def _fault(self, fault: Fault) -> None:
        """End the active run with ``fault`` (or, with none active, report it once), stop the
        robot at once and, for an e-stop, cancel the queued runs."""
        active = self._active
        if active is not None or fault.kind is FaultKind.ESTOP:
            self.cell.halt()
        if fault.kind is FaultKind.ESTOP:
            for start in list(self._pending):
                self._cancel_pending(_Stop(start.run_id, f"cancelled: {fault}"))
        if active is None:
            if self._idle_fault is None or fault.kind is not self._idle_fault.kind:
                self._idle_fault = fault
                self.safety.record(self._measurement.t, fault, None)
                log.warning("safety: %s", fault)
            if self._pending:  # the next run cannot start while the fault holds
                record = self._book.live(self._pending.popleft().run_id)
                self._refuse(record, RunStatus.FAULTED, f"could not start: {fault}")
            return
        self._idle_fault = fault  # a fault that holds on is not reported again when idle
        self.safety.record(self._measurement.t, fault, active.record.id)
        log.warning("run %s faulted: %s", active.record.id, fault)
        self._finish(RunStatus.FAULTED, str(fault), fault)

    def _refuse(self, record: RunRecord, status: RunStatus, reason: str) -> None:
        """A run that could not start ends at once."""
        t = self._measurement.t
        self._book.change(record, status=status, reason=reason, started_at=t, ended_at=t)

    def _finish(self, status: RunStatus, reason: str, fault: Fault | None = None) -> None:
        active = self._active
        if active is None:
            return
        self._active = None
        skill = active.skill
        try:
            skill.exit()
        except Exception:  # the record is closed whatever the skill does
            log.exception("exit of run %s failed", active.record.id)
        t = self._measurement.t
        fields: dict[str, Any] = {"status": status, "reason": reason, "ended_at": t}
        if math.isfinite(skill.position_error):
            fields["position_error"] = skill.position_error
            fields["orientation_error"] = skill.orientation_error
        events = list(active.record.events)
        if isinstance(skill, ProgramExecutor):
            events = [e.as_dict() for e in skill.events]
            fields["force_events"] = list(skill.force_events)
        if fault is not None:
            events.append({"t": t, "path": "safety", "event": f"fault:{fault.kind.value}",
                           "reason": fault.reason})  # fmt: skip
        self._book.change(active.record, events=events, **fields)

    def _apply_commands(self) -> None:
        if self._commands.empty():
            return
        while True:
            try:
                command = self._commands.get_nowait()
            except queue.Empty:
                return
            if isinstance(command, _Start):
                self._pending.append(command)
            elif isinstance(command, _Signal):
                program = self._program()
                if program is not None:
                    program.signal(command.event)
            elif self._active is not None and self._active.record.id == command.run_id:
                self._finish(RunStatus.STOPPED, command.reason)
            else:
                self._cancel_pending(command)

    def _cancel_pending(self, command: _Stop) -> None:
        self._pending = deque(s for s in self._pending if s.run_id != command.run_id)
        record = self._book.live(command.run_id)
        if record.status is RunStatus.QUEUED:
            self._book.change(record, status=RunStatus.STOPPED, reason=command.reason)
