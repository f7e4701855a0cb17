"""Health and status."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, Response
from fastapi import status as http

import controlcore
from server.schemas import Health, Status
from server.services import Services, get_services

router = APIRouter(tags=["system"])


@router.get(
    "/health",
    responses={503: {"model": Health, "description": "the cell's control process has ended"}},
)
def health(services: Annotated[Services, Depends(get_services)], response: Response) -> Health:
    """``ok`` while the cell's control loop runs (what a container health check asks)."""
    if not services.loop.running:
        response.status_code = http.HTTP_503_SERVICE_UNAVAILABLE
        return Health(status="the control process has ended", version=controlcore.__version__)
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
