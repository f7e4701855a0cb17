"""Webhook delivery gives up after its attempts, waiting twice as long after each failure."""

from __future__ import annotations

import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from pathlib import Path
from typing import Any

from server.store import JobStatus, Store, WebhookState
from server.webhook import WebhookSender


class _Failing(BaseHTTPRequestHandler):
    times: list[float] = []  # noqa: RUF012 (shared by the handler instances)

    def do_POST(self) -> None:
        _Failing.times.append(time.monotonic())
        self.rfile.read(int(self.headers["content-length"]))
        self.send_response(503)
        self.end_headers()

    def log_message(self, format: str, *args: Any) -> None:  # silent
        pass


def test_a_failing_webhook_is_tried_with_doubling_delays_then_marked_failed(
    tmp_path: Path,
) -> None:
    server = ThreadingHTTPServer(("127.0.0.1", 0), _Failing)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    jobs = Store.open(tmp_path).jobs
    url = f"http://127.0.0.1:{server.server_address[1]}/hook"
    job, _ = jobs.create("k", "h", "p", {}, url)
    jobs.finish(job.id, JobStatus.FAILED, "test")
    sender = WebhookSender(jobs, lambda j: {"job": j.id}, attempts=4, first_delay=0.05)
    sender.start()  # picks up the pending delivery
    try:
        deadline = time.monotonic() + 10.0
        while jobs.get(job.id).webhook_state is not WebhookState.FAILED:  # type: ignore[union-attr]
            assert time.monotonic() < deadline
            time.sleep(0.02)
    finally:
        sender.stop()
        server.shutdown()
    assert jobs.get(job.id).webhook_attempts == 4  # type: ignore[union-attr]
    assert len(_Failing.times) == 4
    assert sender.delays() == [0.05, 0.1, 0.2]
    # and each wait came before the next attempt
    waited = [b - a for a, b in zip(_Failing.times, _Failing.times[1:], strict=False)]
    assert all(w >= d for w, d in zip(waited, sender.delays(), strict=True))
