"""Runs: start a program on the cell, read its state, stop it."""

from __future__ import annotations

import re
from typing import Annotated

from fastapi import APIRouter, Depends, HTTPException, Path, status

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from server.schemas import RunCreate, RunOut
from server.services import Services, get_services

router = APIRouter(prefix="/runs", tags=["runs"])

_INDEXED = re.compile(r"(.+)\[([0-9]{1,6})\]")
EVENT_NAME = r"^[a-z][a-z0-9_]{0,63}$"

ServicesDep = Annotated[Services, Depends(get_services)]


def program_error_detail(exc: ProgramError) -> list[dict[str, object]]:
    """A ProgramError in the shape of FastAPI's validation errors: ``loc`` names the field."""
    loc: list[str | int] = ["body"]
    for part in exc.field.split("."):  # "children[1]" -> "children", 1
        match = _INDEXED.fullmatch(part)
        if match is None:
            loc.append(part)
        else:
            loc.extend([match[1], int(match[2])])
    return [{"loc": loc, "msg": exc.reason, "type": "value_error.program"}]


@router.post("", status_code=status.HTTP_201_CREATED)
def create_run(body: RunCreate, services: ServicesDep) -> RunOut:
    try:
        record = services.runtime.submit(body.program)
    except ProgramError as exc:
        raise HTTPException(
            status.HTTP_422_UNPROCESSABLE_CONTENT, program_error_detail(exc)
        ) from exc
    except RuntimeStateError as exc:  # the e-stop is engaged
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    return RunOut.of(record)


@router.get("")
def list_runs(services: ServicesDep) -> list[RunOut]:
    return [RunOut.of(r) for r in services.runtime.runs()]


@router.get("/{run_id}")
def get_run(run_id: str, services: ServicesDep) -> RunOut:
    try:
        return RunOut.of(services.runtime.run(run_id))
    except UnknownNameError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}") from exc


@router.post("/{run_id}/stop", status_code=status.HTTP_202_ACCEPTED)
def stop_run(run_id: str, services: ServicesDep) -> RunOut:
    """Request a stop: it takes effect at the next control tick, so the returned record may
    still show the state before the stop. 409 if the run has already ended."""
    try:
        services.runtime.stop(run_id)
        return RunOut.of(services.runtime.run(run_id))
    except UnknownNameError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}") from exc
    except RuntimeStateError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc


@router.post("/{run_id}/events/{event}", status_code=status.HTTP_202_ACCEPTED)
def raise_event(
    run_id: str, event: Annotated[str, Path(pattern=EVENT_NAME)], services: ServicesDep
) -> RunOut:
    """Raise an external event for a running program (``external`` monitors see it from the
    next control tick). 409 unless the run is the active one."""
    runtime = services.runtime
    try:
        record = runtime.run(run_id)
    except UnknownNameError as exc:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}") from exc
    if runtime.active_run_id != run_id:
        raise HTTPException(status.HTTP_409_CONFLICT, f"run {run_id} is {record.status.value}, "
                                                      "not the running one")  # fmt: skip
    runtime.signal(event)
    return RunOut.of(record)
