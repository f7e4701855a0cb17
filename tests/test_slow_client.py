"""A WebSocket client that never reads: it misses frames and is dropped, and the control loop
keeps its timing (compared with the same loop, in the same process, without that client)."""

from __future__ import annotations

import base64
import os
import socket
import time
from collections.abc import Iterator
from dataclasses import dataclass

import pytest

from server.app import create_app
from server.metrics import Metrics, loop_period
from server.services import Services
from server.threaded import serve_in_thread
from tests.serving import ADMIN_TOKEN, app_settings


@dataclass
class Live:
    port: int
    services: Services
    metrics: Metrics


@pytest.fixture(scope="module")
def live(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Live]:
    """The app served by uvicorn on loopback, in a thread of this process."""
    settings = app_settings(
        tmp_path_factory.mktemp("data"), realtime_factor=1.0, control_rate_hz=500.0,
        stream_send_timeout_s=3.0, loop_priority=20,  # less noise from other processes
    )  # fmt: skip
    app = create_app(settings)
    # a small send buffer fills after about a second of frames, as a slow link would
    with serve_in_thread(app, send_buffer=16384) as port:
        yield Live(port, app.state.services, app.state.metrics)


@dataclass(frozen=True)
class Timing:
    """Loop periods observed over a stretch of time, from the metrics histogram."""

    periods: int
    late: int  # periods longer than 1.1 x the target
    overruns: int

    @property
    def late_fraction(self) -> float:
        return self.late / max(self.periods, 1)


def snapshot(live: Live) -> Timing:
    target = live.services.loop.period
    count = late_le = 0.0
    for s in loop_period(live.services.loop).samples:
        if s.name.endswith("_count"):
            count = s.value
        elif s.name.endswith("_bucket") and abs(float(s.labels["le"]) - 1.1 * target) < 1e-9:
            late_le = s.value
    return Timing(int(count), int(count - late_le), live.services.loop.overruns)


def during(live: Live, seconds: float) -> Timing:
    before = snapshot(live)
    time.sleep(seconds)
    after = snapshot(live)
    return Timing(
        after.periods - before.periods, after.late - before.late, after.overruns - before.overruns
    )


def never_reading_client(port: int) -> socket.socket:
    """Opens the stream at the highest rate with every topic, then never reads."""
    sock = socket.socket()
    sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # a small window fills quickly
    sock.connect(("127.0.0.1", port))
    key = base64.b64encode(os.urandom(16)).decode()
    sock.sendall(
        (
            f"GET /api/v1/stream?rate=200 HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n"
            "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Version: 13\r\n"
            f"Sec-WebSocket-Key: {key}\r\nAuthorization: Bearer {ADMIN_TOKEN}\r\n\r\n"
        ).encode()
    )
    status_line = sock.recv(12)
    assert status_line == b"HTTP/1.1 101", status_line
    return sock


def wait_for(condition: object, timeout: float) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if callable(condition) and condition():
            return True
        time.sleep(0.05)
    return False


def test_a_client_that_never_reads_is_skipped_then_dropped_and_the_loop_keeps_time(
    live: Live,
) -> None:
    broadcaster = live.services.broadcaster
    time.sleep(1.0)  # past the start-up ticks
    without = during(live, 2.0)
    sock = never_reading_client(live.port)
    try:
        assert wait_for(lambda: broadcaster.totals()[1] > 0, 20.0), "no frame was skipped"
        with_slow = during(live, 2.0)  # the client's socket is full, its frames are skipped
        assert wait_for(lambda: broadcaster.totals()[2] >= 1, 20.0), "the client was not dropped"
        assert wait_for(lambda: not broadcaster.clients, 5.0)
    finally:
        sock.close()
    # generous margins: the machine is shared, so both stretches see noise; a loop that waited
    # for the client would stop, or be late on nearly every tick
    assert with_slow.periods >= 0.5 * without.periods, (without, with_slow)  # 500 Hz, 2 s each
    assert with_slow.late_fraction <= without.late_fraction + 0.2, (without, with_slow)
    assert with_slow.overruns <= 2 * without.overruns + 20, (without, with_slow)
