"""The memory the web process and a control process share besides the telemetry ring: the
loop's counters and period histogram (written by the control thread, read by the web
process), and the e-stop latch (written by the web process, taken by the control thread at
its next tick, without the pipe or its lock)."""

from __future__ import annotations

import bisect
import time
from typing import Any

import numpy as np

PERIOD_BUCKETS = (0.5, 0.8, 0.9, 0.95, 0.98, 1.02, 1.05, 1.1, 1.2, 1.5, 2.0, 5.0)  # x target
FIELDS = ("ticks", "overruns", "errors", "time", "period_sum", "estop_requests", "estop_taken")
REASON_BYTES = 256  # of an e-stop's reason, UTF-8


def period_buckets(period: float) -> tuple[float, ...]:
    """Upper bounds of the period histogram [s] for a loop of target ``period``."""
    return tuple(period * f for f in PERIOD_BUCKETS)


class SharedState:
    """Views over two shared blocks: ``counters`` (float64, :meth:`size` of them) and
    ``reason`` (:data:`REASON_BYTES` bytes)."""

    def __init__(self, counters: Any, reason: Any, buckets: tuple[float, ...]) -> None:
        self.buckets = buckets
        self._values = np.frombuffer(counters, np.float64)
        self._reason = np.frombuffer(reason, np.uint8)
        self._estop_seen = self._values[FIELDS.index("estop_requests")]

    @staticmethod
    def size(buckets: tuple[float, ...]) -> int:
        return len(FIELDS) + len(buckets) + 1

    def value(self, name: str) -> float:
        return float(self._values[FIELDS.index(name)])

    # --- the control thread -----------------------------------------------------------------
    def record(self, period: float, ticks: int, overruns: int, errors: int, t: float) -> None:
        values = self._values
        values[0], values[1], values[2], values[3] = ticks, overruns, errors, t
        values[4] += period
        values[len(FIELDS) + bisect.bisect_left(self.buckets, period)] += 1.0

    def estop_request(self) -> str | None:
        """The reason of an e-stop asked for since the last call, or None."""
        requested = self._values[5]
        if requested == self._estop_seen:
            return None
        self._estop_seen = requested
        raw = self._reason.tobytes().split(b"\0", 1)[0]
        return raw.decode("utf-8", "replace") or "e-stop"

    def estop_taken(self) -> None:
        self._values[6] = self._estop_seen

    # --- the web process ----------------------------------------------------------------------
    def histogram(self) -> tuple[list[float], float]:
        """Cumulative counts per bucket (the last one +inf) and the sum of the periods [s]."""
        counts = np.cumsum(self._values[len(FIELDS) :])
        return counts.tolist(), float(self._values[4])

    def request_estop(self, reason: str, timeout: float) -> bool:
        """Ask the control thread to engage the e-stop; whether it did within ``timeout`` s
        (callers serialize)."""
        encoded = reason.encode("utf-8")[: REASON_BYTES - 1]
        self._reason[:] = 0
        self._reason[: len(encoded)] = np.frombuffer(encoded, np.uint8)
        number = self._values[5] + 1.0
        self._values[5] = number  # after the reason: the thread reads it once it sees this
        deadline = time.monotonic() + timeout
        while self._values[6] < number:
            if time.monotonic() > deadline:
                return False
            time.sleep(0.0005)
        return True
