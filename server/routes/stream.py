"""Live WebSocket stream of the cell's state and events, per client topics and rate."""

from __future__ import annotations

import asyncio
import contextlib
from typing import Annotated

from fastapi import APIRouter, Query, WebSocket, WebSocketDisconnect
from starlette.exceptions import WebSocketException

from server.auth import WS_POLICY_VIOLATION, ws_subprotocol
from server.broadcast import Broadcaster, Client
from server.frames import TOPICS, stamped
from server.services import Services

router = APIRouter(tags=["stream"])

WS_TRY_AGAIN_LATER = 1013  # close code for a client dropped for being too slow


def parse_topics(value: str | None) -> frozenset[str]:
    """``joints,tool`` -> the topic set; all topics when absent. Raises WebSocketException
    (close 1008) naming an unknown topic."""
    if value is None or not value.strip():
        return frozenset(TOPICS)
    topics = [t.strip() for t in value.split(",") if t.strip()]
    for topic in topics:
        if topic not in TOPICS:
            reason = f"unknown topic {topic!r}; known: {', '.join(TOPICS)}"
            raise WebSocketException(WS_POLICY_VIOLATION, reason[:120])
    return frozenset(topics)


@router.websocket("/stream")
async def stream(
    websocket: WebSocket,
    rate: Annotated[
        float | None, Query(gt=0.0, le=200.0, description="sample frames per second")
    ] = None,
    topics: Annotated[
        str | None, Query(description=f"comma-separated, of {', '.join(TOPICS)}; default all")
    ] = None,
) -> None:
    """Sample frames at ``rate`` with the requested topics, plus each event and hub message
    once. A client that cannot keep up misses sample frames (the newest is sent) and is closed
    with 1013 when it stops taking frames; the control loop never waits for it."""
    services: Services = websocket.app.state.services
    wanted = parse_topics(topics)
    broadcaster: Broadcaster = services.broadcaster
    client = broadcaster.register(wanted, rate or services.settings.stream_rate_hz)
    try:
        await websocket.accept(subprotocol=ws_subprotocol(websocket))
    except BaseException:
        broadcaster.unregister(client)
        raise
    timeout = services.settings.stream_send_timeout_s
    sender = asyncio.create_task(_send(websocket, client, timeout))
    receiver = asyncio.create_task(_receive(websocket))
    try:
        await asyncio.wait({sender, receiver}, return_when=asyncio.FIRST_COMPLETED)
    finally:
        broadcaster.unregister(client)
        for task in (sender, receiver):
            task.cancel()
        with contextlib.suppress(asyncio.CancelledError, Exception):
            await asyncio.gather(sender, receiver)
    if client.dropped is not None:
        with contextlib.suppress(Exception):
            await asyncio.wait_for(websocket.close(WS_TRY_AGAIN_LATER, client.dropped), 1.0)


async def _send(websocket: WebSocket, client: Client, timeout: float) -> None:
    while client.dropped is None:
        await client.wake.wait()
        client.wake.clear()
        while client.dropped is None and (encoded := client.take()) is not None:
            try:
                await asyncio.wait_for(websocket.send_text(stamped(encoded)), timeout)
            except TimeoutError:
                client.drop(f"did not take a frame within {timeout:g} s")
                return
            client.sent += 1


async def _receive(websocket: WebSocket) -> None:
    """Notices the client leaving (messages from it are ignored)."""
    with contextlib.suppress(WebSocketDisconnect):
        while True:
            message = await websocket.receive()
            if message["type"] == "websocket.disconnect":
                return
