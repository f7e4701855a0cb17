"""Logs: JSON lines carry the request fields; the token command manages the store."""

from __future__ import annotations

import json
import logging
import subprocess
import sys
from pathlib import Path

import pytest

from server.logs import JsonLines
from server.tokens import Role, TokenStore
from tests.serving import admin_client, app_settings

ROOT = Path(__file__).resolve().parent.parent


def test_json_lines_carry_the_extra_fields() -> None:
    record = logging.LogRecord("taskbench.access", logging.INFO, "x.py", 1, "GET %s", ("/a",), None)
    record.status, record.duration_ms = 200, 1.5
    line = json.loads(JsonLines().format(record))
    assert line["message"] == "GET /a" and line["level"] == "info"
    assert (line["status"], line["duration_ms"], line["logger"]) == (200, 1.5, "taskbench.access")
    assert line["time"].endswith("Z")


def test_every_request_is_logged_with_method_route_status_and_duration(
    tmp_path: Path, caplog: pytest.LogCaptureFixture
) -> None:
    with (
        admin_client(app_settings(tmp_path, access_log=True)) as client,
        caplog.at_level(logging.INFO, logger="taskbench.access"),
    ):
        client.get("/api/v1/runs/r-1")
    (record,) = [r for r in caplog.records if r.name == "taskbench.access"]
    fields = vars(record)
    assert (fields["method"], fields["path"], fields["status"]) == ("GET", "/api/v1/runs/r-1", 404)
    assert fields["route"] == "/api/v1/runs/{run_id}" and fields["duration_ms"] > 0


def taskbench(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "server.cli", *args], cwd=ROOT,
                          capture_output=True, text=True)  # fmt: skip


def test_the_token_command_creates_lists_and_revokes(tmp_path: Path) -> None:
    where = ("--data-dir", str(tmp_path))
    created = taskbench("token", "create", "--name", "mes", "--role", "operator", *where)
    assert created.returncode == 0, created.stderr
    secret = created.stdout.strip().splitlines()[-1]
    store = TokenStore(tmp_path / "auth.db")
    token = store.authenticate(secret)
    assert token is not None and token.role is Role.OPERATOR
    listed = taskbench("token", "list", *where)
    assert "mes" in listed.stdout and "operator" in listed.stdout and secret not in listed.stdout
    assert taskbench("token", "revoke", "mes", *where).returncode == 0
    assert store.authenticate(secret) is None
    again = taskbench("token", "revoke", "mes", *where)
    assert again.returncode == 2 and "unknown token 'mes'" in again.stderr
    bad = taskbench("token", "create", "--name", "x", "--role", "boss", *where)
    assert bad.returncode == 2 and "invalid choice: 'boss'" in bad.stderr
