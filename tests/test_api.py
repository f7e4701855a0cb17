"""The HTTP API with its lifespan: health, status, runs, the WebSocket stream, errors."""

from __future__ import annotations

import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from server.settings import Settings
from tests.serving import admin_client, app_settings, samples

MOVE = {
    "program": {
        "kind": "move_to",
        "target": {"position": [0.45, 0.1, 0.25], "rpy": [3.14159, 0, 0]},
    }
}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"))) as c:
        yield c


def wait_final(client: TestClient, run_id: str, timeout: float = 20.0) -> dict[str, Any]:
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        run: dict[str, Any] = client.get(f"/api/v1/runs/{run_id}").json()
        if run["status"] in ("succeeded", "failed", "stopped"):
            return run
        time.sleep(0.05)
    raise AssertionError(f"run {run_id} did not finish in {timeout} s")


def test_health(client: TestClient) -> None:
    assert client.get("/api/v1/health").json()["status"] == "ok"


def test_status_reports_robot_rate_and_loop(client: TestClient) -> None:
    status = client.get("/api/v1/status").json()
    assert status["robot"] == "ur5"
    assert status["control_rate_hz"] == 125.0
    assert status["loop"]["running"] is True
    assert status["loop"]["period_target_ms"] == pytest.approx(8.0 / 10.0)
    assert status["viewer_url"] is None


def test_a_run_is_created_and_finishes(client: TestClient) -> None:
    response = client.post("/api/v1/runs", json=MOVE)
    assert response.status_code == 201
    run_id = response.json()["id"]
    run = wait_final(client, run_id)
    assert run["status"] == "succeeded", run["reason"]
    assert isinstance(run["position_error"], float) and run["position_error"] < 0.001
    assert run_id in [r["id"] for r in client.get("/api/v1/runs").json()]


def test_stream_delivers_joint_pose_and_wrench_frames(client: TestClient) -> None:
    with client.websocket_connect("/api/v1/stream?rate=50") as ws:
        frames = samples(ws, 5)
    seqs = [f["seq"] for f in frames]
    assert seqs == sorted(seqs) and len(set(seqs)) == 5
    frame = frames[-1]
    assert len(frame["q"]) == 6
    assert len(frame["tcp"]["position"]) == 3 and len(frame["tcp"]["quat_wxyz"]) == 4
    assert len(frame["wrench"]) == 6
    assert frame["wrench"][2] == pytest.approx(0.4 * 9.81, abs=0.3)  # the tool's weight


def test_stream_frames_follow_a_running_program(client: TestClient) -> None:
    elsewhere = {"program": {"target": {"position": [0.40, -0.15, 0.30], "rpy": [3.14159, 0, 0]}}}
    run_id = client.post("/api/v1/runs", json=elsewhere).json()["id"]  # away from where it is
    with client.websocket_connect("/api/v1/stream?rate=100") as ws:
        frames = samples(ws, 10)
    running = [f for f in frames if f["run"] == {"id": run_id, "status": "running", "active": []}]
    # the solve report shows how well each constraint is met (from the run's first solve on)
    solved = [f for f in running if f["constraints"]]
    assert solved
    assert [c["name"] for c in solved[-1]["constraints"]] == ["move_to"]
    assert solved[-1]["constraints"][0]["residual"] < 1e-6
    wait_final(client, run_id)


@pytest.mark.parametrize(
    ("body", "loc"),
    [
        (
            {"program": {"target": {"position": [0.4, "a", 0.3]}}},
            ["body", "program", "target", "position", 1],
        ),
        (
            {"program": {"target": {"position": [0.4, 0.0]}}},
            ["body", "program", "target", "position", 2],
        ),
        (
            {"program": {"target": {"position": [0.4, 0.0, 0.3]}, "max_speed": -1}},
            ["body", "program", "max_speed"],
        ),
        (
            {"program": {"target": {"position": [0.4, 0.0, 0.3]}, "speed": 1}},
            ["body", "program", "speed"],
        ),
        (
            {"program": {"target": {"position": [2.0, 0.0, 0.3]}}},
            ["body", "program", "target", "position"],
        ),
        ({}, ["body", "program"]),
    ],
)
def test_bad_run_input_gets_422_naming_the_field(
    client: TestClient, body: dict[str, object], loc: list[object]
) -> None:
    before = len(client.get("/api/v1/runs").json())
    response = client.post("/api/v1/runs", json=body)
    assert response.status_code == 422
    assert loc in [error["loc"] for error in response.json()["detail"]]
    assert len(client.get("/api/v1/runs").json()) == before


def test_non_finite_numbers_are_rejected(client: TestClient) -> None:
    raw = '{"program": {"target": {"position": [0.4, NaN, 0.3]}}}'
    response = client.post(
        "/api/v1/runs", content=raw, headers={"content-type": "application/json"}
    )
    assert response.status_code == 422
    assert ["body", "program", "target", "position", 1] in [
        e["loc"] for e in response.json()["detail"]
    ]


def test_stopping_an_ended_run_is_a_conflict(client: TestClient) -> None:
    run_id = client.post("/api/v1/runs", json=MOVE).json()["id"]
    wait_final(client, run_id)
    response = client.post(f"/api/v1/runs/{run_id}/stop")
    assert response.status_code == 409 and "already ended" in response.json()["detail"]


def test_unknown_run_is_404(client: TestClient) -> None:
    assert client.get("/api/v1/runs/doesnotexist").status_code == 404
    assert client.post("/api/v1/runs/doesnotexist/stop").status_code == 404


def test_stop_over_rest(client: TestClient) -> None:
    slow = {"program": {"target": {"position": [0.3, 0.35, 0.4]}, "max_speed": 0.02}}
    run_id = client.post("/api/v1/runs", json=slow).json()["id"]
    assert client.post(f"/api/v1/runs/{run_id}/stop").status_code == 202
    assert wait_final(client, run_id)["status"] == "stopped"


def test_openapi_and_workbench_page_are_served(client: TestClient) -> None:
    schema = client.get("/openapi.json").json()
    assert "/api/v1/runs" in schema["paths"]
    assert client.get("/docs").status_code == 200
    page = client.get("/")
    assert page.status_code == 200 and "taskbench" in page.text
    assert client.get("/web/app.js").status_code == 200


def test_settings_come_from_the_environment(
    monkeypatch: pytest.MonkeyPatch, tmp_path: Path
) -> None:
    monkeypatch.setenv("TASKBENCH_PORT", "9123")
    monkeypatch.setenv("TASKBENCH_DATA_DIR", str(tmp_path))
    monkeypatch.setenv("TASKBENCH_ROBOT", "panda")
    settings = Settings()
    assert (settings.port, settings.data_dir, settings.robot) == (9123, tmp_path, "panda")
    assert settings.host == "127.0.0.1" and settings.viser_port == 8080
    monkeypatch.setenv("TASKBENCH_ROBOT", "kuka")
    with pytest.raises(ValueError, match="unknown robot profile 'kuka'"):
        Settings()


PRESS = {"kind": "program", "name": "approach", "root": {"skill": "move_into_contact",
         "values": {"direction": "-z", "contact_force": 2.0}}}  # fmt: skip


def test_a_program_document_runs_over_rest_and_reports_its_events(client: TestClient) -> None:
    response = client.post("/api/v1/runs", json={"program": PRESS})
    assert response.status_code == 201, response.text
    run = wait_final(client, response.json()["id"], timeout=30.0)
    assert run["status"] == "succeeded", run["reason"]
    assert [e["event"] for e in run["events"]] == ["contact", "done"]


def test_the_stream_shows_the_monitors_of_a_running_program(client: TestClient) -> None:
    wait = {"name": "wait", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
            "monitors": [{"kind": "duration", "event": "waited", "seconds": 2.0}],
            "ends_on": ["waited"]}  # fmt: skip
    program = {"kind": "program", "name": "wait", "skills": [wait], "root": {"skill": "wait"}}
    run_id = client.post("/api/v1/runs", json={"program": program}).json()["id"]
    with client.websocket_connect("/api/v1/stream?rate=100") as ws:
        frames = samples(ws, 10)
    ours = [f for f in frames if f["run"] and f["run"]["id"] == run_id]
    values = [m["value"] for f in ours for m in f["monitors"] if m["value"] is not None]
    assert len(values) >= 2 and values == sorted(values)  # the elapsed time, rising
    wait_final(client, run_id, timeout=30.0)


def test_an_invalid_program_document_names_the_nested_field(client: TestClient) -> None:
    bad = {
        **PRESS,
        "root": {
            "skill": "slide_into_contact",
            "values": {"direction": "x", "press_axis": "-z", "press_force": -1},
        },
    }
    response = client.post("/api/v1/runs", json={"program": bad})
    assert response.status_code == 422
    loc = response.json()["detail"][0]["loc"]
    assert loc == ["body", "program", "root", "values", "press_force"]
    typo = {**PRESS, "root": {"skil": "move"}}
    response = client.post("/api/v1/runs", json={"program": typo})
    assert response.status_code == 422
    assert ["body", "program", "root", "skil"] in [e["loc"] for e in response.json()["detail"]]


def test_the_library_and_the_program_schema_are_served(client: TestClient) -> None:
    skills = {s["name"]: s for s in client.get("/api/v1/skills").json()}
    assert skills["push"]["parameters"]["force"]["unit"] == "N"
    assert skills["push"]["parameters"]["force"]["visibility"] == "required"
    assert client.get("/api/v1/skills/wiggle").status_code == 404
    schema = client.get("/api/v1/schema/program").json()
    assert "ProgramDocument" in str(schema) and "MoveToProgram" in str(schema)


def test_an_external_event_reaches_the_running_program(client: TestClient) -> None:
    wait = {"name": "wait_go", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
            "monitors": [{"kind": "external", "event": "go"}], "ends_on": ["go"]}  # fmt: skip
    program = {"kind": "program", "name": "wait", "skills": [wait], "root": {"skill": "wait_go"},
               "timeout": 30.0}  # fmt: skip
    run_id = client.post("/api/v1/runs", json={"program": program}).json()["id"]
    assert client.post(f"/api/v1/runs/{run_id}/events/Bad-Name").status_code == 422
    deadline = time.monotonic() + 10.0
    while client.get(f"/api/v1/runs/{run_id}").json()["status"] != "running":
        assert time.monotonic() < deadline
        time.sleep(0.02)
    assert client.post(f"/api/v1/runs/{run_id}/events/go").status_code == 202
    run = wait_final(client, run_id)
    assert run["status"] == "succeeded" and [e["event"] for e in run["events"]] == ["go", "done"]
    assert client.post(f"/api/v1/runs/{run_id}/events/go").status_code == 409


def test_the_stream_shows_the_force_band_of_a_pressing_program(client: TestClient) -> None:
    press = {
        "name": "press",
        "kind": "concurrency",
        "children": [
            {"skill": "push", "values": {"axis": "-z", "force": 10.0}},
            {"skill": "hold_pose", "priority": 1},
        ],
        "monitors": [{"kind": "duration", "event": "t", "seconds": 3.0}],
        "ends_on": ["t"],
    }
    program = {"kind": "program", "name": "press", "skills": [press], "root": {"skill": "press"}}
    run_id = client.post("/api/v1/runs", json={"program": program}).json()["id"]
    with client.websocket_connect("/api/v1/stream?rate=100") as ws:
        frames = samples(ws, 20)
    bands = [b for f in frames if f["run"] and f["run"]["id"] == run_id for b in f["bands"]]
    assert bands and bands[-1]["path"] == "program.root.children[0]"
    band = bands[-1]
    assert band["lower"] < band["error"] < band["upper"] or band.get("n_time_shift", 0) > 0
    assert band["steady"] == 3.0  # the push's default band D
    wait_final(client, run_id, timeout=30.0)
