"""A small publish/subscribe hub for discrete messages (run events, identification progress,
synthesis results) that the WebSocket stream forwards to its subscribers.

``publish`` may be called from any thread (a worker, the control thread, a route); it only
appends to a bounded journal under a lock. The stream's producer reads what is new with
:meth:`Hub.since` and hands each message to every client subscribed to its topic, once.
"""

from __future__ import annotations

import json
import math
import threading
import time
from collections import deque
from collections.abc import Mapping
from typing import Any, NamedTuple

from controlcore.errors import UnknownNameError

HUB_TOPICS = ("events", "identification", "synthesis", "sweep")


class Message(NamedTuple):
    seq: int  # 1, 2, ... in publishing order
    topic: str
    published_at: float  # wall clock [s since epoch]
    payload: dict[str, Any]


def finite(value: Any) -> Any:
    """``value`` with NaN and infinities (which JSON cannot carry) replaced by None."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {k: finite(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [finite(v) for v in value]
    return value


class Hub:
    """Thread-safe journal of the last ``capacity`` published messages."""

    def __init__(self, capacity: int = 4096) -> None:
        if capacity < 1:
            raise ValueError(f"capacity must be >= 1, got {capacity}")
        self._journal: deque[Message] = deque(maxlen=capacity)
        self._seq = 0
        self._lock = threading.Lock()

    def publish(self, topic: str, payload: Mapping[str, Any]) -> int:
        """Queue ``payload`` (JSON-serializable) for the subscribers of ``topic``; returns its
        sequence number. Non-finite numbers become null. Raises UnknownNameError for a topic
        outside :data:`HUB_TOPICS` and TypeError for a payload JSON cannot carry."""
        if topic not in HUB_TOPICS:
            raise UnknownNameError("hub topic", topic, HUB_TOPICS)
        data = finite(dict(payload))
        json.dumps(data, allow_nan=False)  # fail in the publisher, not in the stream
        with self._lock:
            self._seq += 1
            self._journal.append(Message(self._seq, topic, time.time(), data))
            return self._seq

    @property
    def last_seq(self) -> int:
        return self._seq

    def since(self, seq: int) -> list[Message]:
        """Messages published after ``seq``, oldest first (those still in the journal)."""
        with self._lock:
            if self._seq <= seq:
                return []
            return [m for m in self._journal if m.seq > seq]
