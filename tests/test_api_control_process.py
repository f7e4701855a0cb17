"""The API when the cell's control process dies (health says so, its open run ends as
interrupted, calls that need the runtime answer 503, PUT /cell starts a new one) and when the
server shuts down with a run open (it is interrupted, with its quality record)."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient

from tests.data_client import API, RUN_DONE, wait_for
from tests.serving import admin_client, app_settings

SLOW = {"program": {"target": {"position": [0.3, 0.35, 0.4]}, "max_speed": 0.02}}


def test_a_dead_control_process_is_reported_and_replaced(tmp_path: Path) -> None:
    with admin_client(app_settings(tmp_path)) as client:
        assert client.get(f"{API}/health").json()["status"] == "ok"
        run_id = client.post(f"{API}/runs", json=SLOW).json()["id"]
        wait_for(client, f"{API}/runs/{run_id}", ("running",))
        pid = client.app.state.services.runtime.process.pid  # type: ignore[attr-defined]
        os.kill(pid, signal.SIGKILL)
        run = wait_for(client, f"{API}/runs/{run_id}", RUN_DONE)
        assert run["status"] == "interrupted" and "control process" in run["reason"]
        health = client.get(f"{API}/health")
        assert health.status_code == 503 and "ended" in health.json()["status"]
        refused = client.post(f"{API}/runs", json=SLOW)
        assert refused.status_code == 503 and "control process" in refused.json()["detail"]
        assert client.get(f"{API}/status").status_code == 503
        assert client.put(f"{API}/cell", json={"robot": "ur5"}).status_code == 200
        assert client.get(f"{API}/health").json()["status"] == "ok"
        quick = {"program": {"target": {"position": [0.3, 0.3, 0.4]}}}
        again = client.post(f"{API}/runs", json=quick).json()["id"]
        assert wait_for(client, f"{API}/runs/{again}", RUN_DONE)["status"] == "succeeded"


def test_the_estop_answers_503_when_no_loop_can_take_it(tmp_path: Path) -> None:
    with admin_client(app_settings(tmp_path)) as client:
        pid = client.app.state.services.runtime.process.pid  # type: ignore[attr-defined]
        os.kill(pid, signal.SIGKILL)
        response = _estop(client)
        assert response.status_code == 503 and "e-stop" in response.json()["detail"]


def _estop(client: TestClient) -> Any:
    deadline = time.monotonic() + 5.0
    while client.app.state.services.loop.running:  # type: ignore[attr-defined]
        assert time.monotonic() < deadline
        time.sleep(0.01)
    return client.post(f"{API}/estop", json={"reason": "test"})


def test_a_run_open_at_a_clean_shutdown_has_its_quality_record_after_it(tmp_path: Path) -> None:
    with admin_client(app_settings(tmp_path)) as client:
        run_id = client.post(f"{API}/runs", json=SLOW).json()["id"]
        wait_for(client, f"{API}/runs/{run_id}", ("running",))
    with admin_client(app_settings(tmp_path)) as client:
        run = client.get(f"{API}/runs/{run_id}").json()
        assert run["status"] == "interrupted" and "shut down" in run["reason"]
        quality = client.get(f"{API}/runs/{run_id}/quality")
        assert quality.status_code == 200 and quality.json()["outcome"] != "succeeded"
