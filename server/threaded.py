"""Serving an app with uvicorn: the listening socket both ways use, and serving from a thread
of this process (tests and benchmarks that need a real socket but want to look inside the
running app)."""

from __future__ import annotations

import socket
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager

import uvicorn
from fastapi import FastAPI


def without_delay(listener: socket.socket) -> socket.socket:
    """``listener`` with Nagle's algorithm off, which the connections it accepts inherit: else
    a response written as head and body waits for the client's delayed acknowledgement of the
    head, 40 ms on Linux, on every request of a kept-alive connection."""
    listener.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return listener


@contextmanager
def serve_in_thread(
    app: FastAPI, send_buffer: int | None = None, timeout: float = 60.0
) -> Iterator[int]:
    """Serve ``app`` on a free loopback port until the block ends; yields the port.
    ``send_buffer`` [bytes] fixes the connections' kernel send buffer (no autotuning), so a
    client that stops reading blocks the server's writes after that much data."""
    listener = without_delay(socket.socket())
    if send_buffer is not None:  # accepted connections inherit it
        listener.setsockopt(socket.SOL_SOCKET, socket.SO_SNDBUF, send_buffer)
    listener.bind(("127.0.0.1", 0))
    port: int = listener.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, log_level="warning"))
    thread = threading.Thread(
        target=server.run, kwargs={"sockets": [listener]}, name="uvicorn", daemon=True
    )
    thread.start()
    deadline = time.monotonic() + timeout
    while not server.started:
        if not thread.is_alive() or time.monotonic() > deadline:
            raise RuntimeError(f"uvicorn did not start within {timeout} s")
        time.sleep(0.05)
    try:
        yield port
    finally:
        server.should_exit = True
        thread.join(10.0)
        listener.close()
