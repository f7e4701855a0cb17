"""How tests reach the API: apps built with a known admin token, clients that send it."""

from __future__ import annotations

from pathlib import Path
from typing import Any

from fastapi.testclient import TestClient
from starlette.websockets import WebSocketDisconnect

from server.app import create_app
from server.settings import Settings

ADMIN_TOKEN = "test-admin-token-0123456789"  # the 'admin' token of every test app
ADMIN = {"Authorization": f"Bearer {ADMIN_TOKEN}"}


def app_settings(data_dir: Path, **overrides: Any) -> Settings:
    """Settings for an in-process app: auth on, the admin token above, no 3D view, quiet."""
    values: dict[str, Any] = {
        "data_dir": data_dir, "robot": "ur5", "realtime_factor": 10.0, "viewer": False,
        "admin_token": ADMIN_TOKEN, "access_log": False,
    }  # fmt: skip
    return Settings(**{**values, **overrides})


def admin_client(settings: Settings) -> TestClient:
    """A TestClient that sends the admin token with every request and WebSocket (enter it with
    ``with`` to run the app's lifespan)."""
    return TestClient(create_app(settings), headers=ADMIN)


def bearer(token: str) -> dict[str, str]:
    return {"Authorization": f"Bearer {token}"}


def samples(ws: Any, n: int) -> list[dict[str, Any]]:
    """The next ``n`` sample frames from a TestClient WebSocket (event frames skipped)."""
    frames: list[dict[str, Any]] = []
    while len(frames) < n:
        frame: dict[str, Any] = ws.receive_json()
        if frame["type"] == "sample":
            frames.append(frame)
    return frames


def refusal(
    client: TestClient, path: str, headers: dict[str, str] | None = None
) -> WebSocketDisconnect:
    """How the server closed a WebSocket it refused (``code``, ``reason``)."""
    try:
        with client.websocket_connect(path, headers=headers or {}) as ws:
            ws.receive_json()
    except WebSocketDisconnect as exc:
        return exc
    raise AssertionError(f"{path} accepted the connection")
