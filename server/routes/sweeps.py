"""Transferability sweeps: one program over a grid of robots and environments, run on the
server's sweep worker (a process pool beside the control loop); progress, cancel, report."""

from __future__ import annotations

import dataclasses
from typing import TYPE_CHECKING, Annotated, Any, Literal

from fastapi import APIRouter, Body, Depends, HTTPException, Query, status

from controlcore.errors import RuntimeStateError, SweepSpecError, UnknownNameError
from controlcore.sweep import METRICS, SweepSpec, build_report
from server.routes.problems import http_error
from server.services import Services, get_services
from server.sweeps import SweepService, SweepStatus

router = APIRouter(prefix="/sweeps", tags=["sweeps"])

ServicesDep = Annotated[Services, Depends(get_services)]
if TYPE_CHECKING:
    Metric = str
else:  # the report's metrics, so the schema lists them and any other is a 422
    Metric = Literal[tuple(METRICS)]


def status_dict(p: SweepStatus) -> dict[str, Any]:
    return {**dataclasses.asdict(p), "state": p.state.value}


def progress(service: SweepService, sweep_id: str) -> dict[str, Any]:
    try:
        return status_dict(service.progress(sweep_id))
    except UnknownNameError as exc:
        raise http_error(exc) from exc


@router.post("", status_code=status.HTTP_201_CREATED)
def start_sweep(
    services: ServicesDep,
    spec: Annotated[dict[str, Any], Body(description="a sweep file's content (kind: sweep)")],
) -> dict[str, Any]:
    """Start a sweep; its cells run one after the other on the sweep worker. The spec is
    checked completely first (422 naming the field, e.g. ``grid.stiffness.1``)."""
    try:
        checked = SweepSpec.from_dict(spec)
    except SweepSpecError as exc:
        raise http_error(exc) from exc
    return progress(services.sweeps, services.sweeps.start(checked))


@router.get("")
def list_sweeps(services: ServicesDep) -> list[dict[str, Any]]:
    """The sweeps of this server, also those stored before a restart, oldest first."""
    return [status_dict(p) for p in services.sweeps.sweeps()]


@router.get("/{sweep_id}")
def get_sweep(sweep_id: str, services: ServicesDep) -> dict[str, Any]:
    return progress(services.sweeps, sweep_id)


@router.post("/{sweep_id}/cancel", status_code=status.HTTP_202_ACCEPTED)
def cancel_sweep(sweep_id: str, services: ServicesDep) -> dict[str, Any]:
    """Cells not yet started are cancelled, running ones finish. 409 once it has ended."""
    service = services.sweeps
    try:
        service.cancel(sweep_id)
    except (UnknownNameError, RuntimeStateError) as exc:
        raise http_error(exc) from exc
    return progress(service, sweep_id)


@router.get("/{sweep_id}/report")
def sweep_report(
    sweep_id: str, services: ServicesDep,
    metric: Annotated[Metric, Query(description="what the table shows")] = "settle_time",
) -> dict[str, Any]:  # fmt: skip
    """Tables robot x stiffness per variant with mean / std per row and column and marked
    outliers; 409 while the sweep runs."""
    service = services.sweeps
    progress(service, sweep_id)  # 404 for an unknown id
    result = service.result(sweep_id)
    if result is None:
        raise HTTPException(status.HTTP_409_CONFLICT, f"sweep {sweep_id} has no result yet")
    report: dict[str, Any] = build_report(result, metric).to_dict()
    return report
