"""The e-stop and the safety layer's state: limits and the faults it reported."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, HTTPException, status
from pydantic import BaseModel, ConfigDict, Field

from controlcore.errors import RuntimeStateError
from server.services import Services, get_services

router = APIRouter(tags=["safety"])

ServicesDep = Annotated[Services, Depends(get_services)]


class EstopRequest(BaseModel):
    model_config = ConfigDict(extra="forbid")

    reason: str = Field("e-stop from the API", min_length=1, max_length=200)


class SafetyEventOut(BaseModel):
    t: float = Field(description="simulated time [s]")
    kind: str = Field(description="estop, sensor_stale, command_stale, force_limit, ...")
    reason: str
    run: str | None = Field(description="the run it ended, if one was active")


class SafetyState(BaseModel):
    estop_engaged: bool
    estop_reason: str | None
    force_limit: float = Field(description="contact force magnitude that faults a run [N]")
    torque_limit: float = Field(description="contact torque magnitude that faults a run [N m]")
    watchdog_cycles: int = Field(description="cycles without a new sensor report that fault")
    workspace_min: list[float] = Field(description="tool centre point box, lower corner [m]")
    workspace_max: list[float] = Field(description="tool centre point box, upper corner [m]")
    events: list[SafetyEventOut] = Field(description="faults reported, oldest first")


def state(services: Services) -> SafetyState:
    safety = services.runtime.safety
    return SafetyState(
        estop_engaged=safety.estop_reason is not None,
        estop_reason=safety.estop_reason,
        force_limit=safety.force_limit,
        torque_limit=safety.torque_limit,
        watchdog_cycles=safety.config.watchdog_cycles,
        workspace_min=safety.workspace_min,
        workspace_max=safety.workspace_max,
        events=[SafetyEventOut(**e.as_dict()) for e in safety.events],
    )


@router.get("/safety")
def get_safety(services: ServicesDep) -> SafetyState:
    return state(services)


@router.post("/estop", status_code=status.HTTP_202_ACCEPTED)
def engage_estop(services: ServicesDep, body: EstopRequest | None = None) -> SafetyState:
    """Engage the e-stop: from the next control tick the robot stands still, the active run
    faults and queued runs are cancelled; new runs are refused (409) until it is reset."""
    services.runtime.estop((body or EstopRequest()).reason)
    return state(services)


@router.post("/estop/reset")
def reset_estop(services: ServicesDep) -> SafetyState:
    """Release the e-stop. 409 if it is not engaged."""
    try:
        services.runtime.reset_estop()
    except RuntimeStateError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    return state(services)
