"""Health and status."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends

import controlcore
from server.schemas import Health, Status
from server.services import Services, get_services

router = APIRouter(tags=["system"])


@router.get("/health")
def health() -> Health:
    return Health(status="ok", version=controlcore.__version__)


@router.get("/status")
def status(services: Annotated[Services, Depends(get_services)]) -> Status:
    runtime, loop = services.runtime, services.loop
    return Status(
        robot=runtime.profile.name,
        robot_name=runtime.profile.display_name,
        control_rate_hz=runtime.profile.control_rate_hz,
        realtime_factor=services.settings.realtime_factor,
        sim_time=runtime.time,
        loop=loop.stats(),
        current_run=runtime.active_run_id,
        viewer_url=services.viewer.url if services.viewer is not None else None,
    )
