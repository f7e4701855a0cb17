"""Live WebSocket stream of the cell's state at a decimated rate."""

from __future__ import annotations

import asyncio
import json
import math
from collections.abc import Sequence
from typing import Annotated

from fastapi import APIRouter, Query, WebSocket, WebSocketDisconnect

from controlcore.itasc.solver import SolveReport
from controlcore.robots.kinematics import quat_wxyz
from controlcore.runtime.telemetry import Sample
from server.services import Services

router = APIRouter(tags=["stream"])


def frame(
    sample: Sample,
    run_id: str | None,
    run_status: str | None,
    report: SolveReport | None,
    monitors: list[tuple[str, str, float]],
    bands: Sequence[tuple[str, dict[str, float | int]]] = (),
) -> str:
    return json.dumps(
        {
            "type": "sample",
            "seq": sample.seq,
            "t": sample.t,
            "q": sample.q.tolist(),
            "qd": sample.qd.tolist(),
            "tcp": {
                "position": sample.tcp_position.tolist(),
                "quat_wxyz": quat_wxyz(sample.tcp_rotation).tolist(),
            },
            "wrench": sample.wrench.tolist(),
            "limit_scale": sample.limit_scale,
            "damping": sample.damping,
            "constraints": [
                {"name": t.name, "level": t.level, "residual": t.residual}
                for t in (report.tasks if report is not None else ())
            ],
            "run": None if run_id is None else {"id": run_id, "status": run_status},
            "bands": [{"path": path, **band} for path, band in bands],
            "monitors": [
                {"path": path, "event": event, "value": value if math.isfinite(value) else None}
                for path, event, value in monitors
            ],
        }
    )


@router.websocket("/stream")
async def stream(
    websocket: WebSocket,
    rate: Annotated[float | None, Query(gt=0.0, le=200.0, description="frames per second")] = None,
) -> None:
    """Sends one JSON frame per period with joints, tool pose and wrench. A slow client only
    delays its own frames; the control loop never waits for it."""
    services: Services = websocket.app.state.services
    period = 1.0 / (rate or services.settings.stream_rate_hz)
    runtime = services.runtime
    await websocket.accept()
    last_seq = -1
    try:
        while True:
            sample = runtime.telemetry.latest()
            if sample is not None and sample.seq != last_seq:
                last_seq = sample.seq
                solve = runtime.active_solve()  # run id and its own last solve, together
                run_id = solve[0] if solve is not None else None
                status = runtime.run(run_id).status.value if run_id is not None else None
                resolution = solve[1] if solve is not None else None
                report = resolution.report if resolution is not None else None
                monitors, bands = runtime.active_monitors(), runtime.active_bands()
                await websocket.send_text(frame(sample, run_id, status, report, monitors, bands))
            await asyncio.sleep(period)
    except WebSocketDisconnect:
        return
