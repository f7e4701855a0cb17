"""Run records: one per started program, from queued to a final state."""

from __future__ import annotations

import enum
import time
from dataclasses import dataclass, field
from typing import Any


class RunStatus(enum.StrEnum):
    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    STOPPED = "stopped"
    INTERRUPTED = "interrupted"  # the process ended while the run was queued or running
    FAULTED = "faulted"  # ended by the safety layer or the e-stop

    @property
    def final(self) -> bool:
        return self is not RunStatus.QUEUED and self is not RunStatus.RUNNING


@dataclass
class RunRecord:
    id: str
    program: dict[str, Any]
    robot: str
    status: RunStatus = RunStatus.QUEUED
    created_at: float = field(default_factory=time.time)  # wall clock [s since epoch]
    started_at: float | None = None  # simulated time [s]
    ended_at: float | None = None  # simulated time [s]
    reason: str = ""
    position_error: float | None = None  # at the end [m]
    orientation_error: float | None = None  # at the end [rad]
    events: list[dict[str, Any]] = field(default_factory=list)  # {t, path, event} in order
    force_events: list[dict[str, Any]] = field(default_factory=list)  # PPC safeguards, in order

    @property
    def duration(self) -> float | None:
        if self.started_at is None or self.ended_at is None:
            return None
        return self.ended_at - self.started_at
