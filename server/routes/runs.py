"""Runs: start a program (inline or stored, with parameters) on the cell, read its state and
its quality record, stop it. Every run is persisted (see ``server.journal``)."""

from __future__ import annotations

from typing import Annotated, Any

from fastapi import APIRouter, Depends, HTTPException, Path, Query, status
from pydantic import BaseModel, Field

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from controlcore.runtime.run import RunStatus
from controlcore.skills.document import ProgramDocument
from controlcore.skills.program import MoveToProgram
from server.catalog.parameters import blame_parameter
from server.quality import QualityRecord
from server.routes.problems import http_error
from server.schemas import RunCreate, RunOut
from server.services import Services, get_services

router = APIRouter(prefix="/runs", tags=["runs"])

EVENT_NAME = r"^[a-z][a-z0-9_]{0,63}$"

ServicesDep = Annotated[Services, Depends(get_services)]


def resolve(
    services: Services, body: RunCreate
) -> tuple[MoveToProgram | ProgramDocument, str | None]:
    """The program a run request names and its stored name; ProgramError at the field."""
    name = body.program_name
    if name is None:
        if body.program is None:
            raise ProgramError("program", "give a program or a program_name")
        if body.parameters:
            raise ProgramError("parameters", "parameters go with a program_name; set the "
                                             "values of an inline program in it")  # fmt: skip
        return body.program, None
    if body.program is not None:
        raise ProgramError("program", "give either a program or a program_name, not both")
    data = services.data
    return data.programs.instantiate(name, body.parameters, data.skills.library), name


def not_found(run_id: str) -> HTTPException:
    return HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")


@router.post("", status_code=status.HTTP_201_CREATED)
def create_run(body: RunCreate, services: ServicesDep) -> RunOut:
    """Queue a run: ``{"program": {...}}`` or ``{"program_name": ..., "parameters": {...}}``.
    422 names the offending field (``parameters.<name>`` for a bad override)."""
    try:
        program, name = resolve(services, body)
        record = services.data.cell.submit(services, program, name)
    except ProgramError as exc:
        raise http_error(blame_parameter(exc, body.parameters)) from exc
    except RuntimeStateError as exc:  # the e-stop is engaged
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    return RunOut.of(record, name)


@router.get("")
def list_runs(
    services: ServicesDep,
    limit: Annotated[int, Query(ge=1, le=1000, description="newest first")] = 100,
    run_status: Annotated[RunStatus | None, Query(alias="status")] = None,
) -> list[RunOut]:
    """Stored runs, newest first (the live state of those still open)."""
    data, runtime = services.data, services.runtime
    out = []
    for stored in data.store.runs.newest(limit, run_status):
        live = (
            data.journal.get(runtime, stored.record.id) if not stored.record.status.final else None
        )
        run = live or stored
        out.append(RunOut.of(run.record, run.program_name))
    return out


class CurrentRun(BaseModel):
    run: RunOut | None = Field(description="the active run; None while the cell is idle")
    sim_time: float = Field(description="[s]")
    elapsed: float | None = Field(description="simulated time since the run started [s]")
    monitors: list[dict[str, Any]] = Field(description="path, event, current value")
    bands: list[dict[str, Any]] = Field(description="path and PPC band state of force constraints")


@router.get("/current")
def current_run(services: ServicesDep) -> CurrentRun:
    """The live state of the active run (none while idle): record, monitors, force bands."""
    runtime = services.runtime
    view, now = runtime.active_view(), runtime.time
    stored = services.data.journal.get(runtime, view.run_id) if view is not None else None
    if view is None or stored is None:
        return CurrentRun(run=None, sim_time=now, elapsed=None, monitors=[], bands=[])
    started = stored.record.started_at
    return CurrentRun(
        run=RunOut.of(stored.record, stored.program_name),
        sim_time=now,
        elapsed=now - started if started is not None else None,
        monitors=[{"path": p, "event": e, "value": v} for p, e, v in view.monitors],
        bands=[{"path": p, **band} for p, band in view.bands],
    )


@router.get("/{run_id}")
def get_run(run_id: str, services: ServicesDep) -> RunOut:
    """A run: live while the cell runs it, from the store afterwards (also across restarts)."""
    stored = services.data.journal.get(services.runtime, run_id)
    if stored is None:
        raise not_found(run_id)
    return RunOut.of(stored.record, stored.program_name)


@router.get("/{run_id}/quality")
def get_quality(run_id: str, services: ServicesDep) -> QualityRecord:
    """Outcome, cycle time, peak contact force, band compliance and events of an ended run.
    409 while the run is open (the record is written within ~0.1 s of its end)."""
    data = services.data
    stored = data.journal.get(services.runtime, run_id)
    if stored is None:
        raise not_found(run_id)
    quality = data.store.quality.get(run_id)
    if quality is None:
        raise HTTPException(status.HTTP_409_CONFLICT, f"run {run_id} is "
                            f"{stored.record.status.value}; no quality record yet")  # fmt: skip
    return QualityRecord.model_validate(quality)


@router.post("/{run_id}/stop", status_code=status.HTTP_202_ACCEPTED)
def stop_run(run_id: str, services: ServicesDep) -> RunOut:
    """Request a stop: it takes effect at the next control tick, so the returned record may
    still show the state before the stop. 409 if the run has already ended."""
    stored = services.data.journal.get(services.runtime, run_id)
    if stored is None:
        raise not_found(run_id)
    try:
        services.runtime.stop(run_id)
    except UnknownNameError as exc:  # a run of an earlier cell or process: it has ended
        raise HTTPException(status.HTTP_409_CONFLICT, f"run {run_id} has already ended "
                            f"({stored.record.status.value})") from exc  # fmt: skip
    except RuntimeStateError as exc:
        raise HTTPException(status.HTTP_409_CONFLICT, str(exc)) from exc
    return RunOut.of(services.runtime.run(run_id), stored.program_name)


@router.post("/{run_id}/events/{event}", status_code=status.HTTP_202_ACCEPTED)
def raise_event(
    run_id: str, event: Annotated[str, Path(pattern=EVENT_NAME)], services: ServicesDep
) -> RunOut:
    """Raise an external event for a running program (``external`` monitors see it from the
    next control tick). 409 unless the run is the active one."""
    runtime = services.runtime
    stored = services.data.journal.get(runtime, run_id)
    if stored is None:
        raise not_found(run_id)
    if runtime.active_run_id != run_id:
        raise HTTPException(status.HTTP_409_CONFLICT, f"run {run_id} is "
                            f"{stored.record.status.value}, not the running one")  # fmt: skip
    runtime.signal(event)
    return RunOut.of(stored.record, stored.program_name)
