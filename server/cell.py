"""The cell configuration (robot profile, environment, interface overrides) and the one door
through which runs reach the runtime.

Runs are checked and submitted under a lock, so a reconfiguration never races a submission;
``PUT /cell`` starts the new runtime's control process while the old one still runs, then
swaps runtime, loop and 3D view and ends the old process. It is refused while any run is open.
"""

from __future__ import annotations

import logging
import threading
import time
from typing import Any

from pydantic import BaseModel, ConfigDict, Field, field_validator

from controlcore.errors import RuntimeStateError
from controlcore.robots.profile import RobotProfile, load_profile
from controlcore.runtime.run import RunRecord
from controlcore.sim.scene import CellSpec
from controlcore.skills.document import ProgramDocument
from controlcore.skills.program import MoveToProgram
from server.catalog.skills import SkillCatalog
from server.cell_process import CellArgs
from server.journal import RunJournal
from server.remote import RemoteRuntime
from server.services import Services
from server.settings import Settings, known_robot
from server.store.cell import CellConfigStore
from server.viewer import SceneViewer

log = logging.getLogger(__name__)


class ProfileOverrides(BaseModel):
    """Interface and sensor settings that replace the robot profile's (None: the profile's)."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    command_delay_cycles: int | None = Field(None, ge=0, le=50, description="control cycles")
    feedback_delay_cycles: int | None = Field(None, ge=0, le=50, description="control cycles")
    noise_force: float | None = Field(None, ge=0.0, le=20.0, description="F/T noise std [N]")
    noise_torque: float | None = Field(None, ge=0.0, le=2.0, description="F/T noise std [N m]")

    def apply(self, profile: RobotProfile) -> RobotProfile:
        data = profile.model_dump()
        for key in ("command_delay_cycles", "feedback_delay_cycles"):
            if getattr(self, key) is not None:
                data[key] = getattr(self, key)
        for key in ("noise_force", "noise_torque"):
            if getattr(self, key) is not None:
                data["ft_sensor"][key] = getattr(self, key)
        return RobotProfile.model_validate(data)


class CellConfig(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    robot: str = Field(description="robot profile name")
    environment: CellSpec = Field(CellSpec(), description="table, plate, fixtures, physics")
    overrides: ProfileOverrides = Field(ProfileOverrides(), description="profile settings replaced")

    _known = field_validator("robot")(known_robot)

    def profile(self) -> RobotProfile:
        return self.overrides.apply(load_profile(self.robot))


class CellOut(BaseModel):
    config: CellConfig = Field(description="as set (PUT /cell takes this)")
    robot_name: str
    control_rate_hz: float
    profile: RobotProfile = Field(description="the effective robot profile (overrides applied)")

    @staticmethod
    def of(config: CellConfig, runtime: RemoteRuntime) -> CellOut:
        p = runtime.profile
        return CellOut(config=config, robot_name=p.display_name,
                       control_rate_hz=p.control_rate_hz, profile=p)  # fmt: skip


class CellBusyError(RuntimeStateError):
    """The cell cannot be reconfigured while a run is open."""


class CellControl:
    def __init__(
        self, config: CellConfig, store: CellConfigStore, journal: RunJournal,
        skills: SkillCatalog, settings: Settings,
    ) -> None:  # fmt: skip
        """``settings``: the control rate override, the pacing and the loop's priority."""
        self.settings = settings
        self.config = config
        self.store = store
        self.journal = journal
        self.skills = skills
        self.lock = threading.RLock()

    def build_runtime(self, config: CellConfig | None = None) -> RemoteRuntime:
        """The runtime for ``config`` (default: the current one), its control process started
        and its loop running."""
        config = config or self.config
        profile = config.profile()
        settings = self.settings
        if settings.control_rate_hz is not None:
            profile = profile.model_copy(update={"control_rate_hz": settings.control_rate_hz})
        return RemoteRuntime(
            CellArgs(profile, config.environment, self.skills.library,
                     realtime_factor=settings.realtime_factor, priority=settings.loop_priority,
                     log_format=settings.log_format)
        )  # fmt: skip

    def check(self, services: Services, program: MoveToProgram | ProgramDocument) -> None:
        """Validate ``program`` for the current cell and library; ProgramError naming the
        field."""
        with self.lock:
            runtime = services.runtime
            runtime.library = self.skills.library
            runtime.check(program)

    def submit(
        self, services: Services, program: MoveToProgram | ProgramDocument,
        program_name: str | None,
    ) -> RunRecord:  # fmt: skip
        """Queue ``program`` and persist its record before returning."""
        with self.lock:
            runtime = services.runtime
            runtime.library = self.skills.library
            record = runtime.submit(program)
            self.journal.track(record, program_name)
            return record

    def busy(self, services: Services) -> str | None:
        """Why the cell cannot be reconfigured now, or None (also when the control process has
        ended: a new one replaces it)."""
        if not services.loop.running:
            return None
        if services.runtime.estop_engaged:  # a new runtime would drop it: release it first
            return "the e-stop is engaged"
        active = services.runtime.active_run_id
        if active is not None:
            return f"run {active} is running"
        open_runs = self.journal.open_runs()
        if open_runs:
            return f"run {open_runs[0]} is queued"
        return None

    def reconfigure(self, services: Services, config: CellConfig) -> None:
        """Rebuild the runtime for ``config`` and swap it in; CellBusyError while a run is open."""
        self._settle(services)
        with self.lock:
            reason = self.busy(services)
            if reason is not None:
                raise CellBusyError(f"the cell cannot change while {reason}")
            runtime = self.build_runtime(config)
            viewer = services.viewer
            services.swap_runtime(runtime)
            if viewer is not None:
                services.viewer = self._new_viewer(viewer, runtime)
            self.config = config
            self.store.put(config.model_dump(mode="json"))
            log.info("cell reconfigured: %s", runtime.profile.display_name)

    def _settle(self, services: Services, timeout: float = 1.0) -> None:
        """Wait (without the lock, up to ``timeout`` s) while runs that have ended in the
        runtime are still being written by the records thread."""
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and services.loop.running:
            open_runs = self.journal.open_runs()
            if not open_runs or not all(services.runtime.run(r).status.final for r in open_runs):
                return
            time.sleep(0.01)

    @staticmethod
    def _new_viewer(viewer: SceneViewer, runtime: RemoteRuntime) -> SceneViewer | None:
        viewer.stop()
        try:
            new = SceneViewer(runtime, viewer.host, viewer.port)
        except Exception:  # the API goes on without a 3D view
            log.exception("the 3D view could not be rebuilt for the new cell")
            return None
        new.start()
        return new


def startup_config(stored: dict[str, Any] | None, robot: str, robot_explicit: bool) -> CellConfig:
    """The cell to start with: the one last set over the API, unless a robot was given
    explicitly (setting or flag) that differs from it."""
    if stored is not None:
        config = CellConfig.model_validate(stored)
        if not robot_explicit or config.robot == robot:
            return config
        log.info("robot %s given explicitly; the stored %s cell is not restored", robot,
                 config.robot)  # fmt: skip
    return CellConfig(robot=robot)
