"""Nothing acknowledged is lost when the server process is killed: a real ``taskbench serve``
is killed with SIGKILL in the middle of a job's run and started again on the same data."""

from __future__ import annotations

import json
import os
import signal
import sqlite3
import subprocess
import time
import urllib.parse
import urllib.request
from pathlib import Path
from typing import Any

from tests.serving import ADMIN, ADMIN_TOKEN
from tests.test_serve import ROOT, TASKBENCH, free_port

HOLD = {"name": "hold_long", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
        "monitors": [{"kind": "duration", "event": "held", "seconds": 600.0}],
        "ends_on": ["held"]}  # fmt: skip
PROGRAM = {"kind": "program", "name": "long hold", "skills": [HOLD], "root": {"skill": "hold_long"},
           "timeout": 900.0}  # fmt: skip


def call(port: int, path: str, body: Any = None, headers: dict[str, str] | None = None) -> Any:
    data = json.dumps(body).encode() if body is not None else None
    url = f"http://127.0.0.1:{port}/api/v1{urllib.parse.quote(path)}"
    headers = {"content-type": "application/json", **ADMIN, **(headers or {})}
    request = urllib.request.Request(url, data=data, headers=headers)
    with urllib.request.urlopen(request, timeout=10) as response:
        return json.loads(response.read())


def serve(data_dir: Path) -> tuple[subprocess.Popen[str], int]:
    port = free_port()
    env = dict(os.environ, TASKBENCH_DATA_DIR=str(data_dir), TASKBENCH_ADMIN_TOKEN=ADMIN_TOKEN)
    process = subprocess.Popen(
        [*TASKBENCH, "serve", "--port", str(port), "--no-viewer", "--realtime-factor", "2"],
        cwd=ROOT, env=env,
        stdout=(data_dir / "serve.log").open("a"), stderr=subprocess.STDOUT, text=True,
    )  # fmt: skip
    deadline = time.monotonic() + 60.0
    while True:
        try:
            call(port, "/health")
            return process, port
        except OSError:
            pass
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            output = (data_dir / "serve.log").read_text()
            raise AssertionError(f"taskbench serve did not answer:\n{output}")
        time.sleep(0.2)


def wait(port: int, path: str, status: str) -> Any:
    deadline = time.monotonic() + 30.0
    while time.monotonic() < deadline:
        body = call(port, path)
        if body["status"] == status:
            return body
        time.sleep(0.1)
    raise AssertionError(f"{path} never became {status}: {body}")


def test_a_killed_server_comes_back_with_program_job_and_interrupted_run(tmp_path: Path) -> None:
    process, port = serve(tmp_path)
    try:
        call(port, "/programs", PROGRAM)
        job = call(port, "/jobs", {"program_name": "long hold"}, {"Idempotency-Key": "part-7"})
        queued = call(port, "/jobs", {"program_name": "long hold"}, {"Idempotency-Key": "part-8"})
        run_id = wait(port, f"/jobs/{job['id']}", "running")["run_id"]
        wait(port, f"/runs/{run_id}", "running")
    finally:
        process.send_signal(signal.SIGKILL)
        process.wait(10)
    process, port = serve(tmp_path)
    try:
        assert call(port, "/programs/long hold")["program"]["root"] == {"skill": "hold_long"}
        run = call(port, f"/runs/{run_id}")
        assert run["status"] == "interrupted" and run["program_name"] == "long hold"
        after = call(port, f"/jobs/{job['id']}")
        assert after["status"] == "interrupted" and after["run_id"] == run_id
        assert call(port, f"/runs/{run_id}/quality")["outcome"] == "fail"
        # the job queued behind it is started after the restart
        deadline = time.monotonic() + 30.0
        while (later := call(port, f"/jobs/{queued['id']}"))["status"] == "queued":
            assert time.monotonic() < deadline, later
            time.sleep(0.1)
        assert later["run_id"] is not None and later["run_id"] != run_id
        repeat = call(port, "/jobs", {"program_name": "long hold"}, {"Idempotency-Key": "part-7"})
        assert repeat["id"] == job["id"]
    finally:
        process.terminate()
        process.wait(10)


def test_serve_refuses_a_database_from_a_newer_taskbench(tmp_path: Path) -> None:
    process, _ = serve(tmp_path)
    process.terminate()
    process.wait(10)
    with sqlite3.connect(tmp_path / "taskbench.db") as conn:
        conn.execute("INSERT INTO schema_version VALUES (99, 'future', 0)")
    env = dict(os.environ, TASKBENCH_DATA_DIR=str(tmp_path))
    out = subprocess.run([*TASKBENCH, "serve", "--no-viewer", "--port", str(free_port())],
                         cwd=ROOT, env=env, capture_output=True, text=True, timeout=60)  # fmt: skip
    assert out.returncode == 2
    assert "schema version 99, newer than this taskbench" in out.stderr
    assert "Traceback" not in out.stderr
