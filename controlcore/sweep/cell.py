"""One cell of a sweep: a headless, unpaced run of the program on one robot and environment.

:func:`run_cell` is a pure function of its parameters (the sensor noise is seeded, nothing
depends on the wall clock but ``wall_time``), so any process on any machine computes the same
metrics. It never raises for a cell that goes wrong: an invalid program for the robot, a
fault, the program's timeout, the cell's time limit or an exception all give a result with
``ok`` false and the reason.
"""

from __future__ import annotations

import dataclasses
import enum
import time
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from controlcore.robots.profile import RobotProfile, load_profile
from controlcore.runtime import RunStatus, Runtime
from controlcore.sensing.filters import LowPass
from controlcore.sim.scene import CellSpec
from controlcore.skills.document import ProgramDocument
from controlcore.skills.executor import ForceReading
from controlcore.sweep.metrics import BandTracker

FORCE_FILTER_TAU = 0.02  # [s] low-pass of the measured force before the band check (noise)


class CellStatus(enum.StrEnum):
    SUCCEEDED = "succeeded"  # the program ended successfully
    SETTLED = "settled"  # ended early: every push had held its band (stop_when_settled)
    FAILED = "failed"  # the program failed (a fault event, its timeout, a refused start)
    TIMEOUT = "timeout"  # the cell's simulated time limit ended it
    ERROR = "error"  # an exception (e.g. the program is invalid on this robot)
    CANCELLED = "cancelled"  # the sweep was cancelled before the cell ran

    @property
    def ok(self) -> bool:
        return self in (CellStatus.SUCCEEDED, CellStatus.SETTLED)


@dataclass(frozen=True)
class CellKey:
    """Where a cell lies in the grid."""

    robot: str
    variant: str
    stiffness: float  # [N/m]
    latency_cycles: int  # added to the profile's command delay
    noise_force: float | None  # F/T force noise std [N]; None: the profile's
    repetition: int


@dataclass(frozen=True)
class CellParams:
    index: int
    key: CellKey
    seed: int
    program: ProgramDocument
    cell: CellSpec
    max_time: float  # [s] simulated
    stop_when_settled: float | None = None  # [s]


@dataclass(frozen=True)
class ForceSkillResult:
    """How one push skill (one entry of it) went, on its low-passed measured force."""

    path: str
    entered_at: float  # run time [s]
    target: float  # [N]
    band: float  # D [N]
    settle_time: float | None  # [s] from the entry (the contact); None: not settled
    peak_force: float  # [N]
    band_violations: int  # exits of the band after it was first reached


@dataclass(frozen=True)
class CellResult:
    index: int
    key: CellKey
    seed: int
    status: CellStatus
    error: str = ""
    cycle_time: float | None = None  # [s] simulated, of a program that ended by itself
    events: int = 0  # program events (monitor firings, completions)
    force_events: int = 0  # PPC safeguard activations
    force_skills: tuple[ForceSkillResult, ...] = ()
    sim_time: float = 0.0  # [s] simulated in the cell (including the tare)
    wall_time: float = 0.0  # [s] wall clock; not a metric, differs between runs

    @property
    def ok(self) -> bool:
        return self.status.ok

    @property
    def settle_time(self) -> float | None:
        """The last push's settle time to be reached (None if any push did not settle)."""
        times = [f.settle_time for f in self.force_skills]
        if not times or any(t is None for t in times):
            return None
        return max(t for t in times if t is not None)

    @property
    def peak_force(self) -> float | None:
        return max((f.peak_force for f in self.force_skills), default=None)

    @property
    def band_violations(self) -> int:
        return sum(f.band_violations for f in self.force_skills)

    def metrics(self) -> dict[str, Any]:
        """Everything but the wall time: equal for equal parameters."""
        out = self.to_dict()
        del out["wall_time"]
        return out

    def to_dict(self) -> dict[str, Any]:
        out = dataclasses.asdict(self)
        out["status"] = self.status.value
        out["ok"] = self.ok
        return out

    @staticmethod
    def from_dict(data: dict[str, Any]) -> CellResult:
        fields = {k: v for k, v in data.items() if k != "ok"}
        return CellResult(
            **{
                **fields,
                "key": CellKey(**data["key"]),
                "status": CellStatus(data["status"]),
                "force_skills": tuple(ForceSkillResult(**f) for f in data["force_skills"]),
            }
        )

    @staticmethod
    def cancelled(params: CellParams) -> CellResult:
        return CellResult(params.index, params.key, params.seed, CellStatus.CANCELLED,
                          "the sweep was cancelled before this cell ran")  # fmt: skip


def cell_profile(key: CellKey) -> RobotProfile:
    """The robot profile of a cell: the named one with its latency and noise (validated)."""
    base = load_profile(key.robot)
    data = base.model_dump()
    data["command_delay_cycles"] = base.command_delay_cycles + key.latency_cycles
    if key.noise_force is not None:
        data["ft_sensor"]["noise_force"] = key.noise_force
    return RobotProfile.model_validate(data)


def cell_spec(params: CellParams) -> CellSpec:
    """The cell of a sweep cell: the plate's stiffness and the noise seed set."""
    data = params.cell.model_dump()
    data["plate"]["stiffness"] = params.key.stiffness
    data["seed"] = params.seed
    return CellSpec.model_validate(data)


class _ForceRecorder:
    """Band trackers of every push skill entry, on the low-passed measured force."""

    def __init__(self) -> None:
        self._tracks: dict[tuple[str, float], tuple[LowPass, BandTracker]] = {}
        self._current: list[BandTracker] = []

    def add(self, readings: Iterable[ForceReading], dt: float) -> None:
        current = []
        for r in readings:
            track = self._tracks.get((r.path, r.entered_at))
            if track is None:
                track = LowPass(FORCE_FILTER_TAU), BandTracker(r.target, r.band)
                self._tracks[(r.path, r.entered_at)] = track
            low_pass, tracker = track
            tracker.update(r.t - r.entered_at, low_pass(r.force, dt))
            current.append(tracker)
        self._current = current

    def settled(self, hold: float) -> bool:
        """Every push active now has been inside its band for ``hold`` seconds."""
        return bool(self._current) and all(t.inside_for() >= hold for t in self._current)

    def results(self) -> tuple[ForceSkillResult, ...]:
        out = []
        for (path, entered_at), (_, tracker) in self._tracks.items():
            m = tracker.metrics()
            out.append(ForceSkillResult(path, entered_at, tracker.target, tracker.band,
                                        m.settle_time, m.peak, m.violations))  # fmt: skip
        return tuple(out)


def run_cell(params: CellParams) -> CellResult:
    """Run one cell; never raises for the cell's own failures (see the module docstring)."""
    started = time.perf_counter()
    try:
        result = _simulate(params)
    except Exception as exc:  # any failure of one cell is that cell's result
        result = CellResult(params.index, params.key, params.seed, CellStatus.ERROR,
                            f"{type(exc).__name__}: {exc}")  # fmt: skip
    return dataclasses.replace(result, wall_time=time.perf_counter() - started)


def _simulate(params: CellParams) -> CellResult:
    runtime = Runtime(cell_profile(params.key), cell_spec(params), telemetry_capacity=64)
    run_id = runtime.submit(params.program).id
    forces = _ForceRecorder()
    end = runtime.time + params.max_time
    hold = params.stop_when_settled
    ended_by: CellStatus | None = None
    runtime.step()  # starts the run
    while runtime.active_run_id == run_id:
        forces.add(runtime.active_forces(), runtime.dt)
        if runtime.time >= end:
            ended_by = CellStatus.TIMEOUT
            runtime.stop(run_id, f"the cell's time limit of {params.max_time:g} s")
        elif hold is not None and forces.settled(hold):
            ended_by = CellStatus.SETTLED
            runtime.stop(run_id, f"every push held its band for {hold:g} s")
        runtime.step()
    record = runtime.run(run_id)
    if ended_by is None:
        ended_by = (
            CellStatus.SUCCEEDED if record.status is RunStatus.SUCCEEDED else CellStatus.FAILED
        )
    return CellResult(
        params.index,
        params.key,
        params.seed,
        ended_by,
        error="" if ended_by.ok else record.reason,
        cycle_time=record.duration if ended_by is CellStatus.SUCCEEDED else None,
        events=len(record.events),
        force_events=len(record.force_events),
        force_skills=forces.results(),
        sim_time=runtime.time,
    )
