"""Request and response models of the REST API (they define the OpenAPI document)."""

from __future__ import annotations

from typing import Any

from pydantic import BaseModel, ConfigDict, Field

from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.skills.program import Program
from server.loop import LoopStats


class RunCreate(BaseModel):
    """Either an inline ``program`` or the name of a stored one with parameter values."""

    model_config = ConfigDict(extra="forbid")

    program: Program | None = Field(
        None,
        description="a program built from skills (kind 'program') or a quick move of the tool "
        "to a pose (kind 'move_to')",
    )
    program_name: str | None = Field(
        None, description="a stored or built-in program (GET /programs), instead of 'program'"
    )
    parameters: dict[str, Any] = Field(
        default_factory=dict,
        description="with program_name: values of the program's parameters, which are its root "
        'skill\'s (GET /programs/{name} lists them), e.g. {"force": 12.0}',
    )


class RunOut(BaseModel):
    id: str
    program_name: str | None = Field(description="the stored program it ran, if any")
    robot: str
    status: RunStatus
    program: dict[str, object]
    created_at: float = Field(description="wall clock [s since epoch]")
    started_at: float | None = Field(description="simulated time [s]")
    ended_at: float | None = Field(description="simulated time [s]")
    duration: float | None = Field(description="simulated run time [s]")
    reason: str
    position_error: float | None = Field(description="at the end [m]")
    orientation_error: float | None = Field(description="at the end [rad]")
    events: list[dict[str, object]] = Field(description="events of the program, in order")
    force_events: list[dict[str, object]] = Field(
        description="PPC safeguard activations (time in the band [s], safeguard, error, bound, "
        "gain a), in order, at most 2000"
    )

    @staticmethod
    def of(record: RunRecord, program_name: str | None = None) -> RunOut:
        return RunOut(
            id=record.id,
            program_name=program_name,
            robot=record.robot,
            status=record.status,
            program=record.program,
            created_at=record.created_at,
            started_at=record.started_at,
            ended_at=record.ended_at,
            duration=record.duration,
            reason=record.reason,
            position_error=record.position_error,
            orientation_error=record.orientation_error,
            events=list(record.events),
            force_events=list(record.force_events),
        )


class Health(BaseModel):
    status: str
    version: str


class Status(BaseModel):
    robot: str
    robot_name: str
    control_rate_hz: float
    realtime_factor: float
    sim_time: float = Field(description="[s]")
    loop: LoopStats
    current_run: str | None
    viewer_url: str | None
