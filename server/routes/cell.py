"""The cell: robot profile, environment (table, plate stiffness, fixtures) and the interface
settings that replace the profile's (delays, F/T noise)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, HTTPException, status

from controlcore.errors import ConfigurationError
from server.cell import CellBusyError, CellConfig, CellOut
from server.services import Services, get_services

router = APIRouter(prefix="/cell", tags=["cell"])

ServicesDep = Annotated[Services, Depends(get_services)]


@router.get("")
def get_cell(services: ServicesDep) -> CellOut:
    """The configuration the cell runs with, and the effective robot profile."""
    return CellOut.of(services.data.cell.config, services.runtime)


@router.put("", responses={409: {"description": "a run is open"}})
def put_cell(config: CellConfig, services: ServicesDep) -> CellOut:
    """Rebuild the simulated cell with another robot, environment or interface settings
    (takes a few seconds; the control loop is stopped, swapped and restarted). Stored, and
    restored at the next start unless a robot is given there explicitly. 409 while a run is
    queued or running; 422 names the invalid field."""
    try:
        services.data.cell.reconfigure(services, config)
    except CellBusyError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    except ConfigurationError as exc:
        detail = [{"loc": ["body", "environment"], "msg": str(exc), "type": "value_error.cell"}]
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, detail) from exc
    return CellOut.of(services.data.cell.config, services.runtime)
