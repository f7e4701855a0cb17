"""The e-stop over HTTP: it faults the running program, refuses new runs until reset, and
the fault is listed with its reason."""

from __future__ import annotations

import time
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.serving import admin_client, app_settings

SLOW_MOVE = {
    "program": {"kind": "move_to", "max_speed": 0.05,
                "target": {"position": [0.45, 0.1, 0.25], "rpy": [3.14159, 0, 0]}}
}  # fmt: skip


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"), realtime_factor=5.0)) as c:
        yield c


def wait_for(client: TestClient, run_id: str, states: set[str]) -> dict[str, Any]:
    end = time.monotonic() + 20.0
    while time.monotonic() < end:
        run: dict[str, Any] = client.get(f"/api/v1/runs/{run_id}").json()
        if run["status"] in states:
            return run
        time.sleep(0.02)
    raise AssertionError(f"run {run_id} never reached {states}")


def test_estop_faults_the_run_and_blocks_new_ones_until_reset(client: TestClient) -> None:
    run_id = client.post("/api/v1/runs", json=SLOW_MOVE).json()["id"]
    wait_for(client, run_id, {"running"})
    response = client.post("/api/v1/estop", json={"reason": "door opened"})
    assert response.status_code == 202
    assert response.json()["estop_engaged"] is True
    run = wait_for(client, run_id, {"faulted", "succeeded", "failed", "stopped"})
    assert (run["status"], run["reason"]) == ("faulted", "estop: door opened")
    refused = client.post("/api/v1/runs", json=SLOW_MOVE)
    assert refused.status_code == 409
    assert "e-stop is engaged" in refused.json()["detail"]
    safety = client.get("/api/v1/safety").json()
    assert [(e["kind"], e["run"]) for e in safety["events"]] == [("estop", run_id)]
    assert safety["force_limit"] == pytest.approx(108.0)  # 90 % of the UR5 sensor's range
    assert client.post("/api/v1/estop/reset").json()["estop_engaged"] is False
    assert client.post("/api/v1/estop/reset").status_code == 409  # not engaged any more
    again = client.post("/api/v1/runs", json=SLOW_MOVE).json()["id"]
    done = {"succeeded", "failed", "stopped", "faulted", "interrupted"}
    assert wait_for(client, again, done)["status"] == "succeeded"


def test_estop_reason_is_checked(client: TestClient) -> None:
    response = client.post("/api/v1/estop", json={"reason": ""})
    assert response.status_code == 422
    assert response.json()["detail"][0]["loc"] == ["body", "reason"]
    assert client.get("/api/v1/safety").json()["estop_engaged"] is False
