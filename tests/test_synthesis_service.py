"""The synthesis service runs jobs in worker processes, reports progress, cancels, respects the
time limit and stores the results."""

from __future__ import annotations

import os
import time
from collections.abc import Iterator
from pathlib import Path

import pytest

from controlcore.controllers.arf import ArfController
from controlcore.errors import UnknownNameError
from controlcore.synthesis import plant_from_modal
from controlcore.synthesis.reference import REFERENCE_BOX, reference_model
from controlcore.synthesis.service import SynthesisRequest, SynthesisService
from controlcore.synthesis.store import JsonControllerStore


def request(time_limit: float | None = 30.0) -> SynthesisRequest:
    return SynthesisRequest(plant_from_modal(reference_model()), 2.0, REFERENCE_BOX, 100.0, 75.0,
                            125.0, time_limit=time_limit, tolerance=0.3)  # fmt: skip


@pytest.fixture
def service(tmp_path: Path) -> Iterator[SynthesisService]:
    with SynthesisService(JsonControllerStore(tmp_path), max_workers=1) as s:
        yield s


def test_job_runs_in_another_process_reports_progress_and_stores_the_result(
    service: SynthesisService,
) -> None:
    job = service.submit(request(), controller_id="axis-z")
    status = service.wait(job, timeout=120.0)
    assert status.state == "succeeded", status.error
    assert status.pid is not None and status.pid != os.getpid()
    assert status.controller_id == "axis-z" and service.store.list() == ["axis-z"]
    assert len(status.progress) >= 3 and status.progress[0]["step"] == 1
    result = service.store.load("axis-z")
    assert result.acceptance.passed
    assert max(s["delta"] for s in status.progress if s["feasible"]) == result.delta
    ArfController(result).reset()
    with pytest.raises(UnknownNameError):
        service.store.load("missing")


def test_cancel_and_time_limit(service: SynthesisService) -> None:
    first = service.submit(request())
    queued = service.submit(request())
    assert service.cancel(queued).state == "cancelled"  # never started
    while service.status(first).state == "queued":
        time.sleep(0.01)
    assert service.status(first).state == "running"
    service.cancel(first)
    status = service.wait(first, timeout=60.0)
    assert status.state == "cancelled" and status.controller_id is None
    limited = service.submit(request(time_limit=0.0), controller_id="limited")
    status = service.wait(limited, timeout=120.0)
    assert status.state == "succeeded" and len(status.progress) == 1
    assert service.store.load("limited").stats.stop_reason == "time limit"
    assert service.store.list() == ["limited"]
