"""MES jobs: idempotency keys, the FIFO queue, cancellation, results, completion webhooks
(delivered to a real local HTTP server, with retries)."""

from __future__ import annotations

import json
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from typing import Any

import pytest
from fastapi.testclient import TestClient

from tests.data_client import API, JOB_DONE, wait_for

HOLD = {"name": "hold_for", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
        "parameters": {"seconds": {"type": "number", "default": 0.2, "minimum": 0.0}},
        "monitors": [{"kind": "duration", "event": "held", "seconds": "$seconds"}],
        "ends_on": ["held"]}  # fmt: skip
PROGRAM = {"kind": "program", "name": "hold part", "skills": [HOLD], "root": {"skill": "hold_for"}}


@pytest.fixture(scope="module")
def client(api: TestClient) -> TestClient:
    """The app with the program the jobs run."""
    assert api.post(f"{API}/programs", json=PROGRAM).status_code == 201
    return api


def post_job(client: TestClient, key: str, **body: Any) -> Any:
    return client.post(f"{API}/jobs", json={"program_name": "hold part", **body},
                       headers={"Idempotency-Key": key})  # fmt: skip


def test_a_job_runs_and_its_result_is_the_quality_record(client: TestClient) -> None:
    response = post_job(client, "part-1", parameters={"seconds": 0.3})
    assert response.status_code == 202, response.text
    job = response.json()
    assert job["status"] in ("queued", "running") and job["idempotency_key"] == "part-1"
    done = wait_for(client, f"{API}/jobs/{job['id']}", JOB_DONE)
    assert done["status"] == "succeeded" and done["run_id"] is not None
    result = client.get(f"{API}/jobs/{job['id']}/result").json()
    assert result["run_id"] == done["run_id"] and result["outcome"] == "pass"
    assert result["cycle_time"] == pytest.approx(0.3, abs=0.02)
    run = client.get(f"{API}/runs/{done['run_id']}").json()
    assert run["program_name"] == "hold part" and run["program"]["root"]["values"] == {
        "seconds": 0.3
    }


def test_a_repeated_request_returns_the_same_job(client: TestClient) -> None:
    first = post_job(client, "part-2", parameters={"seconds": 0.1})
    again = post_job(client, "part-2", parameters={"seconds": 0.1})
    assert (first.status_code, again.status_code) == (202, 200)
    assert again.json()["id"] == first.json()["id"]
    other = post_job(client, "part-2", parameters={"seconds": 0.2})
    assert other.status_code == 409 and first.json()["id"] in other.json()["detail"]
    wait_for(client, f"{API}/jobs/{first.json()['id']}", JOB_DONE)


def test_jobs_run_first_in_first_out_and_a_queued_one_can_be_cancelled(
    client: TestClient,
) -> None:
    ids = [post_job(client, f"fifo-{i}", parameters={"seconds": 0.5}).json()["id"]
           for i in range(3)]  # fmt: skip
    listed = {j["id"]: j for j in client.get(f"{API}/jobs", params={"status": "queued"}).json()}
    assert ids[2] in listed
    ahead = client.get(f"{API}/jobs/{ids[1]}").json()
    third = client.get(f"{API}/jobs/{ids[2]}").json()
    if ahead["status"] == "queued":  # the second was next; it may have started since
        assert ahead["position"] == 0 and third["position"] in (0, 1)
    else:  # the second has started: only the third is left
        assert ahead["position"] is None and third["position"] == 0
    cancelled = client.post(f"{API}/jobs/{ids[2]}/cancel")
    assert cancelled.status_code == 200 and cancelled.json()["status"] == "cancelled"
    first, second = (wait_for(client, f"{API}/jobs/{i}", JOB_DONE) for i in ids[:2])
    assert first["status"] == second["status"] == "succeeded"
    assert first["ended_at"] <= second["started_at"]  # one after the other, in order
    assert client.get(f"{API}/jobs/{ids[2]}").json()["run_id"] is None
    assert client.post(f"{API}/jobs/{ids[2]}/cancel").status_code == 409
    assert client.get(f"{API}/jobs/{ids[2]}/result").status_code == 409
    order = [j["id"] for j in client.get(f"{API}/jobs").json()]
    assert [order.index(i) for i in ids] == sorted(order.index(i) for i in ids)


def test_cancelling_a_running_job_stops_its_run(client: TestClient) -> None:
    job = post_job(client, "long-1", parameters={"seconds": 30.0}).json()
    running = wait_for(client, f"{API}/jobs/{job['id']}", ("running",))
    assert client.get(f"{API}/jobs/{job['id']}/result").status_code == 409
    response = client.post(f"{API}/jobs/{job['id']}/cancel")
    assert response.status_code == 200 and response.json()["cancel_requested"]
    done = wait_for(client, f"{API}/jobs/{job['id']}", JOB_DONE)
    assert done["status"] == "cancelled"
    run = client.get(f"{API}/runs/{running['run_id']}").json()
    assert run["status"] == "stopped"


@pytest.mark.parametrize(
    ("body", "headers", "loc"),
    [
        ({"program_name": "nothing"}, {"Idempotency-Key": "bad-1"}, ["body", "program_name"]),
        ({"program_name": "hold part", "parameters": {"secs": 1}}, {"Idempotency-Key": "bad-2"},
         ["body", "parameters", "secs"]),
        ({"program_name": "hold part", "parameters": {"seconds": -1}},
         {"Idempotency-Key": "bad-3"}, ["body", "parameters", "seconds"]),
        ({"program_name": "hold part", "webhook_url": "not a url"}, {"Idempotency-Key": "bad-4"},
         ["body", "webhook_url"]),
        ({"program_name": "hold part"}, {}, ["header", "idempotency-key"]),
    ],
)  # fmt: skip
def test_a_bad_job_request_names_the_field(
    client: TestClient, body: dict[str, Any], headers: dict[str, str], loc: list[Any]
) -> None:
    response = client.post(f"{API}/jobs", json=body, headers=headers)
    assert response.status_code == 422, response.text
    assert loc in [e["loc"] for e in response.json()["detail"]]
    assert client.get(f"{API}/jobs/nope").status_code == 404


class _Hook(BaseHTTPRequestHandler):
    failures_left = 2  # answer 500 this many times first
    received: list[dict[str, Any]] = []  # noqa: RUF012 (shared by the handler instances)

    def do_POST(self) -> None:
        body = json.loads(self.rfile.read(int(self.headers["content-length"])))
        if _Hook.failures_left > 0:
            _Hook.failures_left -= 1
            self.send_response(500)
        else:
            _Hook.received.append(body)
            self.send_response(204)
        self.end_headers()

    def log_message(self, format: str, *args: Any) -> None:  # silent
        pass


def test_the_webhook_is_retried_until_delivered(client: TestClient) -> None:
    server = ThreadingHTTPServer(("127.0.0.1", 0), _Hook)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    try:
        url = f"http://127.0.0.1:{server.server_address[1]}/done"
        job = post_job(client, "hooked", webhook_url=url).json()
        assert job["webhook_url"] == url
        assert wait_for(client, f"{API}/jobs/{job['id']}", JOB_DONE)["status"] == "succeeded"
        for _ in range(100):  # 0.5 s + 1 s of backoff before the third attempt
            delivered = client.get(f"{API}/jobs/{job['id']}").json()
            if delivered["webhook_state"] == "delivered":
                break
            time.sleep(0.1)
        assert delivered["webhook_state"] == "delivered" and delivered["webhook_attempts"] == 3
        (payload,) = _Hook.received
        assert payload["job"]["id"] == job["id"] and payload["job"]["status"] == "succeeded"
        assert payload["quality"]["outcome"] == "pass"
    finally:
        server.shutdown()
