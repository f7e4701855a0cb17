"""The stream's frames: one ``sample`` frame per period with the topics a client asked for,
and one frame per hub message (``events``, ``identification``, ``synthesis``).

Every frame has ``type``, ``t`` (simulated time [s]) and ``sent_at`` (wall clock when the
server handed it to the socket [s since epoch]); ``sent_at`` is put in front at send time by
:func:`stamped`, so a frame encoded once serves every client with the same topics.
"""

from __future__ import annotations

import json
import math
import time
from typing import Any

from controlcore.robots.kinematics import quat_wxyz
from controlcore.runtime.runtime import Runtime
from controlcore.runtime.telemetry import Sample
from server.hub import HUB_TOPICS, Message

SAMPLE_TOPICS = ("joints", "tool", "wrench", "constraints", "band", "monitors")
TOPICS = (*SAMPLE_TOPICS, *HUB_TOPICS)


class SampleParts:
    """The pieces of one sample's frame, computed once per producer tick (each only when some
    client's topics need it) and combined per topic set."""

    def __init__(self, sample: Sample, runtime: Runtime) -> None:
        self.sample = sample
        self.runtime = runtime
        solve = runtime.active_solve()  # run id and its own last solve, together
        self.run_id = solve[0] if solve is not None else None
        self.resolution = solve[1] if solve is not None else None
        self._status: str | None = None
        self._parts: dict[str, dict[str, Any]] = {}
        self._encoded: dict[frozenset[str], str] = {}

    def _run(self) -> dict[str, Any] | None:
        """The active run: id, status and the paths of its active skills, root first."""
        if self.run_id is None:
            return None
        if self._status is None:
            self._status = self.runtime.run(self.run_id).status.value
        return {"id": self.run_id, "status": self._status, "active": self.runtime.active_paths()}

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
        if topic == "constraints":
            report = self.resolution.report if self.resolution is not None else None
            tasks = report.tasks if report is not None else ()
            return {
                "constraints": [
                    {"name": t.name, "level": t.level, "residual": t.residual} for t in tasks
                ],
                "limit_scale": s.limit_scale,
                "damping": s.damping,
            }
        if topic == "band":
            bands = self.runtime.active_bands()
            return {"bands": [{"path": path, **band} for path, band in bands]}
        if topic == "monitors":
            monitors = self.runtime.active_monitors()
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
                "type": "sample", "seq": self.sample.seq, "t": self.sample.t, "run": self._run(),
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
