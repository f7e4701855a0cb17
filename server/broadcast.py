"""Fan-out of the live stream: one producer, one bounded send queue per client.

The producer (an asyncio task) reads the telemetry ring and the hub at the fastest rate any
client asked for and fills each client's queue; each client's own sender drains it. Sample
frames are "latest wins": a client whose previous sample is still unsent has it replaced
(counted as skipped). Discrete messages (events, identification, synthesis) are never
skipped: a client more than ``backlog`` of them behind, or whose socket does not take a frame
within ``send_timeout`` seconds, is dropped. Nothing here waits for a client, and the control
process only writes the shared ring and answers short calls, so a slow client cannot slow the
loop.
"""

from __future__ import annotations

import asyncio
import itertools
import logging
import time
from collections import deque
from dataclasses import dataclass, field

from controlcore.runtime.readers import ActiveView
from controlcore.runtime.telemetry import Sample
from server.cell_process import ControlProcessError
from server.events import EventWatcher
from server.frames import SAMPLE_TOPICS, SampleParts, message_frame
from server.hub import Hub, Message
from server.remote import RemoteRuntime

log = logging.getLogger(__name__)

MAX_PRODUCER_PERIOD = 0.02  # hub messages are forwarded at least this often [s]


@dataclass(eq=False)
class Client:
    """One subscriber: its topics, its period [s] and its bounded queue."""

    id: int
    topics: frozenset[str]
    period: float
    backlog: int
    next_due: float = 0.0
    last_seq: int = -1
    sample: str | None = None  # the newest unsent sample frame
    messages: deque[str] = field(default_factory=deque)
    wake: asyncio.Event = field(default_factory=asyncio.Event)
    sent: int = 0
    skipped: int = 0
    dropped: str | None = None  # why the server dropped it

    @property
    def wants_samples(self) -> bool:
        return not self.topics.isdisjoint(SAMPLE_TOPICS)

    @property
    def depth(self) -> int:
        """Frames waiting to be sent."""
        return len(self.messages) + (self.sample is not None)

    def put_sample(self, encoded: str) -> None:
        if self.sample is not None:
            self.skipped += 1
        self.sample = encoded
        self.wake.set()

    def put_message(self, encoded: str) -> None:
        if len(self.messages) >= self.backlog:
            self.drop(f"more than {self.backlog} messages behind")
            return
        self.messages.append(encoded)
        self.wake.set()

    def drop(self, reason: str) -> None:
        if self.dropped is None:
            self.dropped = reason
        self.wake.set()

    def take(self) -> str | None:
        """The next frame to send: messages in order, then the newest sample."""
        if self.messages:
            return self.messages.popleft()
        encoded, self.sample = self.sample, None
        return encoded


class Broadcaster:
    def __init__(
        self, runtime: RemoteRuntime, hub: Hub, watcher: EventWatcher, backlog: int
    ) -> None:
        self.runtime = runtime
        self.hub = hub
        self.watcher = watcher
        self.backlog = backlog
        self.clients: set[Client] = set()
        self.sent = 0  # totals over clients that have left, plus the current ones
        self.skipped = 0
        self.dropped = 0
        self._ids = itertools.count(1)
        self._changed = asyncio.Event()
        self._hub_seq = hub.last_seq
        self._watching = False  # whether the last tick polled the event watcher

    def register(self, topics: frozenset[str], rate: float) -> Client:
        client = Client(next(self._ids), topics, 1.0 / rate, self.backlog)
        client.next_due = time.monotonic()
        self.clients.add(client)
        self._changed.set()
        return client

    def follow(self, runtime: RemoteRuntime) -> None:
        """Stream from a new runtime and loop (the cell was rebuilt)."""
        self.runtime = runtime
        self.watcher.follow(runtime)

    def unregister(self, client: Client) -> None:
        if client in self.clients:
            self.clients.discard(client)
            self.sent += client.sent
            self.skipped += client.skipped
            self.dropped += client.dropped is not None

    def totals(self) -> tuple[int, int, int]:
        """Frames sent and skipped, clients dropped, since the start."""
        live = list(self.clients)
        return (
            self.sent + sum(c.sent for c in live),
            self.skipped + sum(c.skipped for c in live),
            self.dropped + sum(c.dropped is not None for c in live),
        )

    async def run(self) -> None:
        """The producer; runs until cancelled. What it reads of the runtime it reads on a
        worker thread (those are calls to the control process), so the event loop serving
        the sockets and the API never waits for them."""
        paused = False
        while True:
            if not self.clients:
                self._changed.clear()
                await self._changed.wait()
                self._hub_seq = self.hub.last_seq  # a stream is live, not a history
                continue
            now = time.monotonic()
            clients = [c for c in self.clients if c.dropped is None]
            try:
                reading = await asyncio.to_thread(self.read, now, clients)
                self.fill(now, clients, reading)
                paused = False
            except ControlProcessError as exc:  # until PUT /cell starts a new one
                if not paused:
                    log.error("the stream pauses: %s", exc)
                paused = True
                await asyncio.sleep(1.0)
                continue
            except Exception:  # one bad frame must not end the stream for everyone
                log.exception("stream producer failed")
            due = [c.next_due for c in self.clients if c.wants_samples]
            wait = min([MAX_PRODUCER_PERIOD, *(d - now for d in due)])
            await asyncio.sleep(max(wait, 0.001))

    def read(self, now: float, clients: list[Client]) -> _Reading:
        """What this pass sends (worker thread): new hub messages and, if a client is due, the
        latest sample with the active run's view."""
        watching = any("events" in c.topics for c in clients)
        if watching and not self._watching:
            self.watcher.reset()
        self._watching = watching
        if watching:
            self.watcher.poll()
        messages = self.hub.since(self._hub_seq)
        t = self.runtime.time if messages else 0.0
        due = any(c.wants_samples and now >= c.next_due for c in clients)
        sample = self.runtime.telemetry.latest() if due else None
        view = self.runtime.active_view() if sample is not None else None
        return _Reading(messages, t, sample, view)

    def fill(self, now: float, clients: list[Client], reading: _Reading) -> None:
        """Queue the frames of ``reading`` for ``clients`` (event loop)."""
        if reading.messages:
            self._hub_seq = reading.messages[-1].seq
            for message in reading.messages:
                encoded = message_frame(message, reading.t)
                for client in clients:
                    if message.topic in client.topics:
                        client.put_message(encoded)
        due = [c for c in clients if c.wants_samples and now >= c.next_due]
        if not due or reading.sample is None:
            return
        sample = reading.sample
        parts = SampleParts(sample, reading.view)
        for client in due:
            client.next_due = max(client.next_due + client.period, now)
            if sample.seq != client.last_seq:
                client.last_seq = sample.seq
                client.put_sample(parts.encoded(client.topics))


@dataclass(frozen=True)
class _Reading:
    messages: list[Message]
    t: float  # simulated time when the messages were read [s]
    sample: Sample | None
    view: ActiveView | None
