"""Runs of stored programs with parameters, persisted records, the live state, quality
records and recordings (CSV, MCAP)."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from mcap.reader import make_reader

from controlcore.runtime.run import RunRecord, RunStatus
from server.store import Store
from tests.data_client import API, RUN_DONE, data_client, press_part, wait_for, wait_quality

HOLD = {"name": "hold_for", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
        "parameters": {"seconds": {"type": "number", "default": 0.2, "minimum": 0.0}},
        "monitors": [{"kind": "duration", "event": "held", "seconds": "$seconds"}],
        "ends_on": ["held"]}  # fmt: skip


@pytest.fixture(scope="module")
def pressed(api: TestClient) -> dict[str, Any]:
    """A run of the built-in press program with a 6 N force, and its quality record."""
    assert api.post(f"{API}/programs", json=press_part()).status_code == 201
    body = {"program_name": "press part", "parameters": {"force": 6.0, "seconds": 1.0}}
    response = api.post(f"{API}/runs", json=body)
    assert response.status_code == 201, response.text
    run = response.json()
    assert run["program_name"] == "press part"
    values = run["program"]["root"]["values"]
    assert values == {"force": 6.0, "seconds": 1.0}  # the snapshot carries the overrides
    return {"run": run, "quality": wait_quality(api, run["id"], timeout=60.0)}


def test_a_stored_program_runs_with_its_parameters(pressed: dict[str, Any]) -> None:
    quality = pressed["quality"]
    assert quality["outcome"] == "pass" and quality["status"] == "succeeded"
    assert quality["program_name"] == "press part"
    # pressing with 6 N along -z: the plate pushes back with about 6 N along +z at the end
    assert 5.0 < quality["peak_force"]["z"] < 30.0
    assert quality["peak_force"]["magnitude"] >= quality["peak_force"]["z"]
    assert [e["event"] for e in quality["events"]][-1] == "done"


def test_the_quality_record_measures_the_press(api: TestClient, pressed: dict[str, Any]) -> None:
    quality = pressed["quality"]
    (band,) = quality["bands"]
    assert band["path"] == "program.root.children[2].children[0]"
    assert band["samples"] > 0 and 0.5 <= band["inside_fraction"] <= 1.0
    assert quality["band_compliance"] == band["inside_fraction"]
    assert band["violations"] == len({e["t"] for e in api.get(
        f"{API}/runs/{pressed['run']['id']}").json()["force_events"]
        if e["safeguard"] in ("time_shift", "lower_a")})  # fmt: skip
    recording = quality["recording"]
    assert recording["gaps"] == []
    duration = quality["cycle_time"]
    assert recording["samples"] == round(duration / recording["control_period"]) + 1


def test_the_recording_downloads_as_csv_with_every_tick(
    api: TestClient, pressed: dict[str, Any]
) -> None:
    run_id = pressed["run"]["id"]
    text = api.get(f"{API}/runs/{run_id}/recording.csv").text
    rows = list(csv.DictReader(io.StringIO(text)))
    assert len(rows) == pressed["quality"]["recording"]["samples"]
    seq = np.array([int(r["seq"]) for r in rows])
    assert np.all(np.diff(seq) == 1)
    t = np.array([float(r["t"]) for r in rows])
    assert np.allclose(np.diff(t), 0.008)  # the UR5's 125 Hz
    force_z = max(float(r["contact_fz"]) for r in rows)
    assert force_z == pytest.approx(pressed["quality"]["peak_force"]["z"], rel=1e-6)
    assert {"q_5", "tcp_qw", "wrench_tz", "plate_deflection"} <= set(rows[0])


def test_the_recording_downloads_as_mcap_with_json_channels(
    api: TestClient, pressed: dict[str, Any]
) -> None:
    run_id = pressed["run"]["id"]
    response = api.get(f"{API}/runs/{run_id}/recording.mcap")
    assert response.status_code == 200
    reader = make_reader(io.BytesIO(response.content))
    summary = reader.get_summary()
    assert summary is not None
    topics = {c.topic: c for c in summary.channels.values()}
    assert {"/joint_state", "/tcp_pose", "/wrench", "/bands", "/events"} <= set(topics)
    assert all(c.message_encoding == "json" for c in topics.values())
    assert all(s.encoding == "jsonschema" for s in summary.schemas.values())
    counts = summary.statistics.channel_message_counts if summary.statistics else {}
    assert counts[topics["/wrench"].id] == pressed["quality"]["recording"]["samples"]
    events = [json.loads(m.data) for _, c, m in reader.iter_messages(topics=["/events"])]
    assert [e["event"] for e in events] == [e["event"] for e in pressed["quality"]["events"]]


def test_runs_are_listed_from_the_store_newest_first(
    api: TestClient, pressed: dict[str, Any]
) -> None:
    program = {"kind": "program", "name": "hold", "skills": [HOLD], "root": {"skill": "hold_for"}}
    run_id = api.post(f"{API}/runs", json={"program": program}).json()["id"]
    wait_for(api, f"{API}/runs/{run_id}", RUN_DONE)
    runs = api.get(f"{API}/runs", params={"limit": 2}).json()
    assert [r["id"] for r in runs] == [run_id, pressed["run"]["id"]]
    succeeded = api.get(f"{API}/runs", params={"status": "succeeded"}).json()
    assert {run_id, pressed["run"]["id"]} <= {r["id"] for r in succeeded}


def test_the_current_run_shows_its_live_state(api: TestClient) -> None:
    program = {"kind": "program", "name": "hold", "skills": [HOLD],
               "root": {"skill": "hold_for", "values": {"seconds": 3.0}}}  # fmt: skip
    run_id = api.post(f"{API}/runs", json={"program": program}).json()["id"]
    wait_for(api, f"{API}/runs/{run_id}", ("running",))
    current = api.get(f"{API}/runs/current").json()
    assert current["run"]["id"] == run_id and current["elapsed"] >= 0.0
    assert [m["event"] for m in current["monitors"]] == ["held"]
    api.post(f"{API}/runs/{run_id}/stop")
    assert wait_for(api, f"{API}/runs/{run_id}", RUN_DONE)["status"] == "stopped"
    idle = api.get(f"{API}/runs/current").json()
    assert idle["run"] is None and idle["monitors"] == []


@pytest.mark.parametrize(
    ("body", "loc"),
    [
        ({"program_name": "press part", "parameters": {"forse": 1.0}},
         ["body", "parameters", "forse"]),
        ({"program_name": "press part", "parameters": {"force": 500.0}},
         ["body", "parameters", "force"]),
        ({"program_name": "approach plate", "parameters": {"speed": 1.0}},
         ["body", "parameters", "speed"]),
        ({"program_name": "no such program"}, ["body", "program_name"]),
        ({"program_name": "press on plate", "program": {"target": {"position": [0.4, 0, 0.3]}}},
         ["body", "program"]),
    ],
)  # fmt: skip
def test_a_bad_stored_run_request_names_the_field(
    api: TestClient, pressed: dict[str, Any], body: dict[str, Any], loc: list[Any]
) -> None:
    response = api.post(f"{API}/runs", json=body)
    assert response.status_code == 422, response.text
    assert response.json()["detail"][0]["loc"] == loc


def test_quality_of_an_unknown_or_open_run(api: TestClient) -> None:
    assert api.get(f"{API}/runs/nope/quality").status_code == 404
    assert api.get(f"{API}/runs/nope/recording.csv").status_code == 404
    program = {"kind": "program", "name": "hold", "skills": [HOLD],
               "root": {"skill": "hold_for", "values": {"seconds": 5.0}}}  # fmt: skip
    run_id = api.post(f"{API}/runs", json={"program": program}).json()["id"]
    assert api.get(f"{API}/runs/{run_id}/quality").status_code == 409
    assert api.get(f"{API}/runs/{run_id}/recording").status_code == 404
    api.post(f"{API}/runs/{run_id}/stop")
    quality = wait_quality(api, run_id)
    assert quality["outcome"] == "fail" and quality["status"] == "stopped"


def test_runs_left_running_by_a_dead_process_come_back_interrupted(tmp_path: Path) -> None:
    store = Store.open(tmp_path)
    left = RunRecord("deadbeef0001", {"kind": "program"}, "ur5", status=RunStatus.RUNNING)
    store.runs.insert(left, "press on plate")
    store.close()
    with data_client(tmp_path) as api:
        run = api.get(f"{API}/runs/deadbeef0001").json()
        assert run["status"] == "interrupted" and "server stopped" in run["reason"]
        assert run["program_name"] == "press on plate"
        quality = api.get(f"{API}/runs/deadbeef0001/quality").json()
        assert quality["outcome"] == "fail" and quality["recording"] is None
        assert api.post(f"{API}/runs/deadbeef0001/stop").status_code == 409
