"""The ``taskbench`` command as a user runs it: a real server process, a real 3D view."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest
import websockets.sync.client

from tests.serving import ADMIN, ADMIN_TOKEN

TASKBENCH = [sys.executable, "-m", "server.cli"]
ROOT = Path(__file__).resolve().parent.parent


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        port: int = s.getsockname()[1]
        return port


def get(url: str, data: bytes | None = None) -> tuple[int, str]:
    headers = {"content-type": "application/json", **ADMIN}
    request = urllib.request.Request(url, data=data, headers=headers)
    with urllib.request.urlopen(request, timeout=5) as response:
        return response.status, response.read().decode()


@pytest.fixture(scope="module")
def served(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[int, int]]:
    api, viewer = free_port(), free_port()
    env = dict(os.environ, TASKBENCH_DATA_DIR=str(tmp_path_factory.mktemp("data")),
               TASKBENCH_ADMIN_TOKEN=ADMIN_TOKEN)  # fmt: skip
    process = subprocess.Popen(
        [*TASKBENCH, "serve", "--port", str(api), "--viser-port", str(viewer),
         "--realtime-factor", "4"],
        cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    try:
        deadline = time.monotonic() + 60.0
        while True:
            try:
                if get(f"http://127.0.0.1:{api}/api/v1/health")[0] == 200:
                    break
            except OSError:
                pass
            if process.poll() is not None or time.monotonic() > deadline:
                output = process.stdout.read() if process.stdout else ""
                raise AssertionError(f"taskbench serve did not answer within 60 s:\n{output}")
            time.sleep(0.2)
        yield api, viewer
    finally:
        process.terminate()
        process.wait(10)


def test_serve_answers_health_and_serves_the_3d_view(served: tuple[int, int]) -> None:
    api, viewer = served
    status = json.loads(get(f"http://127.0.0.1:{api}/api/v1/status")[1])
    assert status["viewer_url"] == f"http://127.0.0.1:{viewer}"
    code, page = get(f"http://127.0.0.1:{viewer}/")
    assert code == 200 and "<html" in page.lower()


def test_a_rest_run_completes_while_the_websocket_streams(served: tuple[int, int]) -> None:
    api, _ = served
    body = {"program": {"target": {"position": [0.45, 0.1, 0.25], "rpy": [3.14159, 0.0, 0.0]}}}
    code, text = get(f"http://127.0.0.1:{api}/api/v1/runs", json.dumps(body).encode())
    assert code == 201
    run_id = json.loads(text)["id"]
    frames = []
    url = f"ws://127.0.0.1:{api}/api/v1/stream?rate=30&topics=joints,tool"
    with websockets.sync.client.connect(url, subprotocols=["bearer", ADMIN_TOKEN]) as ws:  # type: ignore[list-item]
        deadline = time.monotonic() + 30.0
        while time.monotonic() < deadline:
            frames.append(json.loads(ws.recv(timeout=5)))
            run = json.loads(get(f"http://127.0.0.1:{api}/api/v1/runs/{run_id}")[1])
            if run["status"] != "queued" and run["status"] != "running":
                break
    assert run["status"] == "succeeded", run
    assert any(f["run"] == {"id": run_id, "status": "running", "active": []} for f in frames)
    times = [f["t"] for f in frames]
    assert times == sorted(times) and len(frames) >= 10


def test_help_lists_the_commands() -> None:
    out = subprocess.run(
        [*TASKBENCH, "--help"], cwd=ROOT, capture_output=True, text=True, check=True
    )
    assert "serve" in out.stdout and "run" in out.stdout


def test_serve_rejects_an_unknown_robot_with_a_message() -> None:
    out = subprocess.run(
        [*TASKBENCH, "serve", "--robot", "kuka", "--no-viewer"], cwd=ROOT, capture_output=True,
        text=True,
    )  # fmt: skip
    assert out.returncode == 2
    assert "unknown robot profile 'kuka'" in out.stderr
    assert "Traceback" not in out.stderr
