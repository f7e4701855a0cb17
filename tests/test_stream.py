"""The WebSocket stream: topics, per-client rate, events once each, hub messages, metrics."""

from __future__ import annotations

import itertools
import statistics
import time
from collections.abc import Iterator
from typing import Any

import pytest
from fastapi.testclient import TestClient
from prometheus_client.parser import text_string_to_metric_families

from controlcore.errors import UnknownNameError
from server.frames import TOPICS
from server.hub import Hub
from server.services import Services
from tests.serving import admin_client, app_settings, refusal, samples

PRESS = {"kind": "program", "name": "approach", "root": {"skill": "move_into_contact",
         "values": {"direction": "-z", "contact_force": 2.0}}}  # fmt: skip


@pytest.fixture(scope="module")
def client(tmp_path_factory: pytest.TempPathFactory) -> Iterator[TestClient]:
    with admin_client(app_settings(tmp_path_factory.mktemp("data"))) as c:
        yield c


def services(client: TestClient) -> Services:
    found: Services = client.app.state.services  # type: ignore[attr-defined]
    return found


def test_a_topic_subset_carries_only_its_fields(client: TestClient) -> None:
    with client.websocket_connect("/api/v1/stream?topics=joints&rate=50") as ws:
        frames = [ws.receive_json() for _ in range(3)]
    for frame in frames:
        assert frame["type"] == "sample"
        assert len(frame["q"]) == 6 and len(frame["qd"]) == 6
        assert "tcp" not in frame and "wrench" not in frame and "constraints" not in frame
        assert frame["t"] > 0 and abs(frame["sent_at"] - time.time()) < 5.0
        assert frame["wall"] <= frame["sent_at"] < frame["wall"] + 5.0  # the tick came first
    with client.websocket_connect("/api/v1/stream?topics=wrench,tool&rate=50") as ws:
        frame = ws.receive_json()
    assert set(frame) == {"type", "seq", "t", "wall", "sent_at", "run", "wrench", "tcp"}


def test_an_unknown_topic_is_refused_by_name(client: TestClient) -> None:
    refused = refusal(client, "/api/v1/stream?topics=joints,torques")
    assert refused.code == 1008
    assert "'torques'" in refused.reason and "joints" in refused.reason


def interval(client: TestClient, rate: float, n: int = 6) -> float:
    """Median wall-clock time between consecutive frames at ``rate`` frames per second [s]."""
    with client.websocket_connect(f"/api/v1/stream?topics=joints&rate={rate}") as ws:
        times = [f["sent_at"] for f in samples(ws, n)]
    return statistics.median(b - a for a, b in itertools.pairwise(times))


def test_each_client_gets_its_own_rate(client: TestClient) -> None:
    with client.websocket_connect("/api/v1/stream?topics=joints&rate=5"):  # a slow neighbour
        slow, fast = interval(client, 5.0), interval(client, 25.0)
    assert 3.0 < slow / fast < 8.0, (slow, fast)  # 0.2 s and 0.04 s apart


def test_run_events_arrive_once_each_in_order(client: TestClient) -> None:
    with client.websocket_connect("/api/v1/stream?topics=events") as ws:
        run_id = client.post("/api/v1/runs", json={"program": PRESS}).json()["id"]
        events: list[dict[str, Any]] = []
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            frame = ws.receive_json()
            assert frame["type"] == "events" and frame["sent_at"] > 0
            data = frame["data"]
            if data.get("run") == run_id:
                events.append(data)
            if data.get("kind") == "status" and data["status"] in ("succeeded", "failed"):
                break
    statuses = [e["status"] for e in events if e["kind"] == "status"]
    assert statuses == ["queued", "running", "succeeded"], events
    fired = [e["event"] for e in events if e["kind"] == "event"]
    assert fired == ["contact", "done"]
    assert events.index(next(e for e in events if e["kind"] == "event")) > 1  # after running


def test_hub_messages_reach_their_topics_subscribers_only(client: TestClient) -> None:
    hub = services(client).hub
    with (
        client.websocket_connect("/api/v1/stream?topics=identification") as ident,
        client.websocket_connect("/api/v1/stream?topics=synthesis,joints&rate=50") as other,
    ):
        deadline = time.monotonic() + 5.0
        while len(services(client).broadcaster.clients) < 2:  # both registered
            assert time.monotonic() < deadline
            time.sleep(0.005)
        seq = hub.publish("identification", {"step": 3, "trace": 0.5, "bad": float("nan")})
        frame = ident.receive_json()
        frames = samples(other, 10)
    assert frame["type"] == "identification" and frame["seq"] == seq
    assert frame["data"] == {"step": 3, "trace": 0.5, "bad": None}
    assert all(f["type"] == "sample" for f in frames)


def test_the_hub_names_unknown_topics() -> None:
    with pytest.raises(UnknownNameError, match="unknown hub topic 'weather'; known: events"):
        Hub().publish("weather", {})
    assert set(TOPICS) >= {"joints", "tool", "wrench", "constraints", "band", "monitors"}


def test_metrics_parse_and_report_loop_stream_and_requests(client: TestClient) -> None:
    assert client.get("/api/v1/runs/r-404").status_code == 404
    with client.websocket_connect("/api/v1/stream?topics=joints&rate=50") as ws:
        samples(ws, 2)
        text = client.get("/metrics").text
    families = {f.name: f for f in text_string_to_metric_families(text)}
    for name in (
        "taskbench_loop_period_seconds", "taskbench_loop_ticks", "taskbench_loop_overruns",
        "taskbench_runtime_command_queue_depth", "taskbench_stream_clients",
        "taskbench_stream_queue_depth", "taskbench_stream_frames_sent",
        "taskbench_http_requests", "taskbench_http_request_duration_seconds",
    ):  # fmt: skip
        assert name in families, name
    value = {s.name: s.value for f in families.values() for s in f.samples if not s.labels}
    assert value["taskbench_stream_clients"] >= 1
    assert value["taskbench_loop_ticks_total"] > 10
    assert value["taskbench_loop_period_seconds_count"] > 10
    assert value["taskbench_stream_frames_sent_total"] >= 2
    requests = {
        (s.labels["method"], s.labels["route"], s.labels["status"])
        for s in families["taskbench_http_requests"].samples
        if s.name.endswith("_total")
    }
    assert ("GET", "/api/v1/runs/{run_id}", "404") in requests  # by template, not by id


def test_metrics_need_a_token(client: TestClient) -> None:
    assert client.get("/metrics", headers={"Authorization": ""}).status_code == 401
