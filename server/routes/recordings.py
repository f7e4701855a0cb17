"""A run's full-rate recording: what it holds, and the file as CSV or MCAP."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, HTTPException, status
from fastapi.responses import FileResponse, StreamingResponse

from server.recording.export import csv_lines, write_mcap
from server.recording.recording import Recording, RecordingInfo
from server.services import Services, get_services
from server.store.runs import StoredRun

router = APIRouter(prefix="/runs", tags=["recordings"])

ServicesDep = Annotated[Services, Depends(get_services)]


def _load(services: Services, run_id: str) -> tuple[StoredRun, Recording]:
    data = services.data
    stored = data.journal.get(services.runtime, run_id)
    if stored is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no run {run_id!r}")
    path = data.recorder.path(run_id)
    if not path.is_file():
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"run {run_id} "
                            f"({stored.record.status.value}) has no recording"
                            + ("" if stored.record.status.final else " yet"))  # fmt: skip
    return stored, Recording.load(path)


@router.get("/{run_id}/recording")
def recording_info(run_id: str, services: ServicesDep) -> RecordingInfo:
    """Samples, time span, control period and gaps of the run's recording (404 while the
    run is open or if it never started)."""
    return _load(services, run_id)[1].info()


@router.get("/{run_id}/recording.csv", response_class=StreamingResponse,
            responses={200: {"content": {"text/csv": {}}}})  # fmt: skip
def recording_csv(run_id: str, services: ServicesDep) -> StreamingResponse:
    """One row per control tick: seq, t [s], tick_us, q_*, qd_*, q_true_*, qd_cmd_* [rad,
    rad/s], tcp_x..z [m], tcp_qw..qz, wrench_fx..tz (sensor axes, tared) [N, N m],
    contact_fx..fz (world, tool weight removed) [N], limit_scale, top_residual, damping,
    plate_deflection [m]. Gaps show as jumps of seq."""
    _, recording = _load(services, run_id)
    return StreamingResponse(csv_lines(recording), media_type="text/csv", headers={
        "content-disposition": f'attachment; filename="{run_id}.csv"'})  # fmt: skip


@router.get("/{run_id}/recording.mcap", response_class=FileResponse,
            responses={200: {"content": {"application/octet-stream": {}}}})  # fmt: skip
def recording_mcap(run_id: str, services: ServicesDep) -> FileResponse:
    """The recording as MCAP with JSON-schema channels (/joint_state, /tcp_pose, /wrench,
    /solver, /plate, /bands, /events), log time = simulated time; opens in Foxglove."""
    stored, recording = _load(services, run_id)
    path = services.data.recorder.path(run_id).with_suffix(".mcap")
    if not path.is_file():  # written once, on the first request
        write_mcap(recording, stored.record.events, stored.record.started_at or 0.0, path)
    return FileResponse(path, media_type="application/octet-stream", filename=f"{run_id}.mcap")
