"""The stream's frames: one ``sample`` frame per period with the topics a client asked for,
and one frame per hub message (``events``, ``identification``, ``synthesis``).

Every frame has ``type``, ``t`` (simulated time [s]) and ``sent_at`` (wall clock when the
server handed it to the socket [s since epoch]), put in front at send time by :func:`stamped`
so a frame encoded once serves every client with the same topics. A sample frame also has
``wall``, the wall clock when its tick started: ``receipt - wall`` is the stream's latency.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

from controlcore.robots.kinematics import quat_wxyz
from controlcore.runtime.readers import ActiveView
from controlcore.runtime.telemetry import Sample
from server.hub import HUB_TOPICS, Message

SAMPLE_TOPICS = ("joints", "tool", "wrench", "constraints", "band", "monitors")
TOPICS = (*SAMPLE_TOPICS, *HUB_TOPICS)


class SampleParts:
    """The pieces of one sample's frame, computed once per producer tick (each only when some
    client's topics need it) and combined per topic set. ``view``: the active run, read once
    for the tick (None when idle)."""

    def __init__(self, sample: Sample, view: ActiveView | None) -> None:
        self.sample = sample
        self.view = view
        self._parts: dict[str, dict[str, Any]] = {}
        self._encoded: dict[frozenset[str], str] = {}

    def _run(self) -> dict[str, Any] | None:
        """The active run: id, status and the paths of its active skills, root first."""
        view = self.view
        if view is None:
            return None
        return {"id": view.run_id, "status": view.status.value, "active": view.paths}

    def _part(self, topic: str) -> dict[str, Any]:
        if topic not in self._parts:
            self._parts[topic] = self._compute(topic)
        return self._parts[topic]

    def _compute(self, topic: str) -> dict[str, Any]:
        s = self.sample
        if topic == "joints":
            return {"q": s.q.tolist(), "qd": s.qd.tolist()}
        if topic == "tool":
            rotation = quat_wxyz(s.tcp_rotation).tolist()
            return {"tcp": {"position": s.tcp_position.tolist(), "quat_wxyz": rotation}}
        if topic == "wrench":
            return {"wrench": s.wrench.tolist()}
        view = self.view
        if topic == "constraints":
            constraints = view.constraints if view is not None else []
            return {
                "constraints": [
                    {"name": name, "level": level, "residual": residual}
                    for name, level, residual in constraints
                ],
                "limit_scale": s.limit_scale,
                "damping": s.damping,
            }
        if topic == "band":
            bands = view.bands if view is not None else []
            return {"bands": [{"path": path, **band} for path, band in bands]}
        if topic == "monitors":
            monitors = view.monitors if view is not None else []
            return {
                "monitors": [
                    {"path": p, "event": e, "value": v if math.isfinite(v) else None}
                    for p, e, v in monitors
                ]
            }
        raise ValueError(f"{topic!r} is not a sample topic")

    def encoded(self, topics: frozenset[str]) -> str:
        """The frame for a client subscribed to ``topics`` (sample topics among them), as JSON
        without ``sent_at``."""
        if topics not in self._encoded:
            frame: dict[str, Any] = {
                "type": "sample", "seq": self.sample.seq, "t": self.sample.t,
                "wall": self.sample.wall, "run": self._run(),
            }  # fmt: skip
            for topic in SAMPLE_TOPICS:
                if topic in topics:
                    frame.update(self._part(topic))
            self._encoded[topics] = json.dumps(frame)
        return self._encoded[topics]


def message_frame(message: Message, t: float) -> str:
    """A hub message as a frame; ``t`` is the payload's own simulated time if it has one,
    else the simulated time when the stream forwarded it."""
    payload_t = message.payload.get("t")
    frame = {
        "type": message.topic,
        "seq": message.seq,
        "t": payload_t if isinstance(payload_t, int | float) else t,
        "published_at": message.published_at,
        "data": message.payload,
    }
    return json.dumps(frame)


def stamped(encoded: str) -> str:
    """``encoded`` (a JSON object) with ``sent_at`` = now in front."""
    return f'{{"sent_at": {time.time():.6f}, {encoded[1:]}'
