"""Identification, synthesis and sweeps over HTTP: start, follow (also on the stream), stop
or cancel, apply; errors name the field or the state."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.serving import admin_client, app_settings

API = "/api/v1"
EXCITE = {"kind": "program", "name": "excite", "skills": [
    {"name": "excite_z", "kind": "concurrency", "children": [
        {"skill": "excite", "priority": 0, "values": {"axis": "z", "speed": 0.05}},
        {"skill": "hold_pose", "priority": 1}],
     "monitors": [{"kind": "duration", "event": "enough", "seconds": 15.0}],
     "ends_on": ["enough"]}], "root": {"skill": "excite_z"}}  # fmt: skip
# a velocity model like the UR5's servo (8 Hz, damping 0.6, with its delay as a real pole)
MODEL = {"pairs": [[-23.8, 39.4]], "reals": [-60.2], "b": [-94.5, 14.1, 109.6], "d": 0.0}


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"))) as c:
        yield c


def until(
    client: TestClient, url: str, done: Callable[[dict[str, Any]], bool], timeout: float = 60.0
) -> dict[str, Any]:
    """GET ``url`` until ``done`` holds for its JSON."""
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value: dict[str, Any] = client.get(url).json()
        if done(value):
            return value
        time.sleep(0.1)
    raise AssertionError(f"{url} did not get there in {timeout} s: {value}")


def ended(run: dict[str, Any]) -> bool:
    return run["status"] not in ("queued", "running")


def test_an_identification_follows_the_watched_skill(client: TestClient) -> None:
    bad = client.post(f"{API}/identifications", json={"axis": "q"})
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"] == ["body", "axis"]
    started = client.post(f"{API}/identifications", json={"model": "z", "watch": "excite_z"})
    assert started.status_code == 201, started.text
    ident = started.json()
    assert client.post(f"{API}/identifications", json={}).status_code == 409  # one at a time
    with client.websocket_connect(f"{API}/stream?topics=identification,joints&rate=20") as ws:
        run = client.post(f"{API}/runs", json={"program": EXCITE}).json()
        ident_frames: list[dict[str, Any]] = []
        active: list[list[str]] = []
        for _ in range(600):  # 30 s at most
            frame = ws.receive_json()
            if frame["type"] == "identification":
                ident_frames.append(frame)
            elif frame["type"] == "sample" and frame["run"] is not None:
                active.append(frame["run"]["active"][:2])
            if ident_frames and active:
                break
    assert ident_frames[-1]["data"]["id"] == ident["id"]
    assert active[-1] == ["program.root", "program.root.children[0]"]  # the excitation skill
    url = f"{API}/identifications/{ident['id']}"
    state = until(client, url, lambda s: s["samples"] > 300 and s["error"] is not None)
    assert state["model"]["poles"] and state["axis"] == "z"
    finished = until(client, f"{API}/runs/{run['id']}", ended)
    assert finished["status"] == "succeeded", finished["reason"]
    with_history = client.get(f"{API}/identifications/{ident['id']}?history=true").json()
    assert len(with_history["history"]) > 3
    stopped = client.post(f"{API}/identifications/{ident['id']}/stop")
    assert stopped.status_code == 202 and stopped.json()["state"] == "stopped"
    assert client.post(f"{API}/identifications/{ident['id']}/stop").status_code == 409
    assert client.get(f"{API}/identifications/nope").status_code == 404


def test_a_synthesized_controller_is_applied_to_move_to(client: TestClient) -> None:
    bad = client.post(f"{API}/syntheses", json={"model": MODEL, "x0_box": [0.3, 0.2]})
    assert bad.status_code == 422 and bad.json()["detail"][0]["loc"] == ["body", "x0_box"]
    neither = client.post(f"{API}/syntheses", json={})
    assert neither.json()["detail"][0]["loc"] == ["body", "identification"]
    started = client.post(f"{API}/syntheses", json={"model": MODEL})
    assert started.status_code == 202, started.text
    sid = started.json()["id"]
    done = until(client, f"{API}/syntheses/{sid}",
                 lambda s: s["state"] in ("succeeded", "failed"), 120.0)  # fmt: skip
    assert done["state"] == "succeeded", done["error"]
    result = done["result"]
    assert result["delta"] > 0 and result["acceptance"]["passed"]
    step = result["step_response"]
    assert step["position"][-1] == pytest.approx(step["target"], abs=0.01)
    assert max(step["command"]) <= 0.2 + 1e-9  # it saturates at u_max, never beyond
    assert client.post(f"{API}/syntheses/{sid}/cancel").status_code == 409  # already ended
    applied = client.post(f"{API}/syntheses/{sid}/apply", json={"name": "z_arf"})
    assert applied.status_code == 200 and applied.json()["applied_as"] == ["z_arf"]
    move = {"kind": "program", "name": "up", "root": {"skill": "move_to", "values": {
        "position": [0.45, 0.0, 0.35], "controller": "arf", "arf": "z_arf"}}}  # fmt: skip
    run = client.post(f"{API}/runs", json={"program": move}).json()
    moved = until(client, f"{API}/runs/{run['id']}", ended)
    assert moved["status"] == "succeeded", moved["reason"]


def test_a_sweep_runs_and_reports(client: TestClient) -> None:
    spec = {"kind": "sweep", "name": "tiny", "program": {"name": "press_on_plate",
            "overrides": {"press_and_hold": {"seconds": 1.0}}},
            "grid": {"robots": ["ur5"], "stiffness": [10800]}, "max_time": 20.0}  # fmt: skip
    bad = client.post(f"{API}/sweeps", json={**spec, "grid": {"robots": ["ur5"],
                                                              "stiffness": [-1]}})  # fmt: skip
    assert bad.status_code == 422 and "grid" in bad.json()["detail"][0]["loc"]
    with client.websocket_connect(f"{API}/stream?topics=sweep") as ws:
        started = client.post(f"{API}/sweeps", json=spec)
        assert started.status_code == 201, started.text
        sweep_id = started.json()["id"]
        frame = ws.receive_json()  # its progress is on the stream
    assert frame["type"] == "sweep" and frame["data"]["id"] == sweep_id
    done = until(client, f"{API}/sweeps/{sweep_id}",
                 lambda s: s["state"] in ("finished", "failed", "cancelled"), 120.0)  # fmt: skip
    assert done["state"] == "finished" and done["done"] == done["total"] == 1
    report = client.get(f"{API}/sweeps/{sweep_id}/report?metric=peak_force").json()
    [table] = report["tables"]
    assert table["robots"] == ["ur5"] and table["cells"][0][0]["value"] > 5.0  # pressed 10 N
    assert sweep_id in [s["id"] for s in client.get(f"{API}/sweeps").json()]
    assert client.post(f"{API}/sweeps/{sweep_id}/cancel").status_code == 409
    assert client.get(f"{API}/sweeps/nope").status_code == 404


def test_applied_controllers_come_back_after_a_restart(tmp_path: Path) -> None:
    with admin_client(app_settings(tmp_path)) as first:
        sid = first.post(f"{API}/syntheses", json={"model": MODEL}).json()["id"]
        until(first, f"{API}/syntheses/{sid}", lambda s: s["state"] == "succeeded", 120.0)
        assert first.post(f"{API}/syntheses/{sid}/apply", json={"name": "lift"}).is_success
    with admin_client(app_settings(tmp_path)) as second:  # the same data directory
        board = second.app.state.services.runtime.board  # type: ignore[attr-defined]
        end = time.monotonic() + 10.0
        while board.controller("lift") is None and time.monotonic() < end:
            time.sleep(0.05)  # published by the tuning thread as it starts
        stored = board.controller("lift")
    assert stored is not None and stored["u_max"] == pytest.approx(0.2)
