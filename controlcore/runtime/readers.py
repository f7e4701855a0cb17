"""What other threads may read of the active run: its program's bands, forces, monitors and
active skills, its events so far, its last solve and target. Each reader takes one reference
to the active run and reads the snapshots its executor publishes at the end of a tick, never
the live tree; the control tick replaces the reference, it never changes what was read.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import pinocchio as pin

from controlcore.itasc.resolver import Resolution
from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.skills.executor import ForceReading, ProgramExecutor
from controlcore.skills.move_to import MoveToSkill


@dataclass
class _Active:
    record: RunRecord
    skill: MoveToSkill | ProgramExecutor
    t0: float
    resolution: Resolution | None = None  # of this run's last tick


@dataclass(frozen=True)
class ActiveView:
    """The active run as the live stream shows it, read from one reference (plain data)."""

    run_id: str
    status: RunStatus
    paths: list[str]  # active skills, root first
    bands: list[tuple[str, dict[str, float | int]]]  # (path, PPC band state)
    monitors: list[tuple[str, str, float]]  # (path, event, current value)
    constraints: list[tuple[str, int, float]]  # (name, level, residual) of the last solve


class ActiveRunReaders:
    """Mixed into the runtime, which sets ``_active`` and ``_watch``."""

    _active: _Active | None
    _watch: str | None

    def _program(self) -> ProgramExecutor | None:
        """The active run's program executor (none for a quick move or when idle)."""
        active = self._active
        if active is None or not isinstance(active.skill, ProgramExecutor):
            return None
        return active.skill

    def active_forces(self) -> list[ForceReading]:
        """Force readings of the active program's push skills at the last tick (any thread)."""
        program = self._program()
        return program.force_readings() if program is not None else []

    def active_events(self) -> tuple[str, list[dict[str, Any]], list[dict[str, Any]]] | None:
        """Id of the active run, its program's events so far ({t, path, event}) and its PPC
        safeguard activations, in order (copies; safe from any thread)."""
        active = self._active
        if active is None:
            return None
        skill = active.skill
        if not isinstance(skill, ProgramExecutor):
            return active.record.id, [], []
        events = [e.as_dict() for e in list(skill.events)]
        return active.record.id, events, list(skill.force_events)

    def active_target(self) -> pin.SE3 | None:
        """Target pose of the active move, if any (a copy; safe from any thread)."""
        active = self._active
        return active.skill.target_pose() if active is not None else None

    @property
    def active_run_id(self) -> str | None:
        active = self._active
        return active.record.id if active is not None else None

    def active_view(self) -> ActiveView | None:
        """All of the above the stream shows, of one run (any thread); None when idle."""
        active = self._active
        if active is None:
            return None
        program = active.skill if isinstance(active.skill, ProgramExecutor) else None
        report = active.resolution.report if active.resolution is not None else None
        return ActiveView(
            run_id=active.record.id,
            status=active.record.status,
            paths=[path for path, _ in program.active_nodes()] if program is not None else [],
            bands=program.bands() if program is not None else [],
            monitors=program.monitor_values() if program is not None else [],
            constraints=[(t.name, t.level, t.residual) for t in report.tasks] if report else [],
        )

    def _watched(self) -> bool:
        selector = self._watch
        if selector is None or self._active is None:
            return False
        if selector == "*":
            return True
        program = self._program()
        return program is not None and any(
            name == selector or path.startswith(selector) for path, name in program.active_nodes()
        )
