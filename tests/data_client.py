"""A test client on a fresh data directory, and waiting for runs and jobs to end."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import yaml
from fastapi.testclient import TestClient

from tests.serving import admin_client, app_settings

API = "/api/v1"
PRESS_ON_PLATE = (
    Path(__file__).resolve().parent.parent / "skill_library/programs/press_on_plate.yaml"
)


def data_client(data_dir: Path, robot: str = "ur5") -> TestClient:
    """The app on ``data_dir`` with the admin token on every request (enter it with ``with``)."""
    return admin_client(app_settings(data_dir, robot=robot))


def wait_for(client: TestClient, url: str, done: tuple[str, ...], timeout: float = 30.0) -> Any:
    """GET ``url`` until its ``status`` is one of ``done``."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        body = client.get(url).json()
        if body["status"] in done:
            return body
        time.sleep(0.05)
    raise AssertionError(f"{url} did not reach {done} in {timeout} s: {body}")


RUN_DONE = ("succeeded", "failed", "stopped", "faulted", "interrupted")
JOB_DONE = ("succeeded", "failed", "cancelled", "interrupted")


def wait_quality(client: TestClient, run_id: str, timeout: float = 30.0) -> Any:
    """The run's quality record, once written (shortly after the run ends)."""
    wait_for(client, f"{API}/runs/{run_id}", RUN_DONE, timeout)
    end = time.monotonic() + 5.0
    while time.monotonic() < end:
        response = client.get(f"{API}/runs/{run_id}/quality")
        if response.status_code == 200:
            return response.json()
        time.sleep(0.05)
    raise AssertionError(f"no quality record for run {run_id}")


def press_part() -> dict[str, Any]:
    """The example *press on plate* with two program parameters (its root skill's), force and
    seconds, as an MES would store it."""
    program: dict[str, Any] = yaml.safe_load(PRESS_ON_PLATE.read_text())
    root = next(s for s in program["skills"] if s["name"] == program["root"]["skill"])
    root["parameters"] = {
        "force": {"type": "number", "unit": "N", "default": 10.0, "minimum": 0.0, "maximum": 50.0},
        "seconds": {"type": "number", "unit": "s", "default": 2.0, "minimum": 0.0},
    }
    root["children"][2]["values"] = {"force": "$force", "seconds": "$seconds"}
    return {**program, "name": "press part"}
