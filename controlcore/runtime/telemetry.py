"""Telemetry ring buffer: the control tick writes one sample per cycle, readers take copies.

The lock is held only while one row is copied in or out, never across a physics step, so a
slow reader cannot stall the loop.
"""

from __future__ import annotations

import threading
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class Sample(NamedTuple):
    seq: int  # tick counter since the runtime started
    t: float  # simulated time [s]
    tick_us: float  # compute time of the tick (without the wait of a paced loop) [us]
    q: Vector  # measured joint positions (nq,) [rad]
    qd: Vector  # measured joint velocities (nq,) [rad/s]
    q_true: Vector  # simulator joint positions (nq,) at the start of this tick [rad]; the
    # measured q is feedback_delay_cycles older, so the two differ while the arm moves
    qd_cmd: Vector  # commanded joint velocities (nq,) [rad/s]
    tcp_position: Vector  # (3,) [m], from the measured q
    tcp_rotation: Vector  # (3, 3) rotation matrix, world from tcp
    wrench: Vector  # (6,) sensor frame, tared (bias removed, tool weight still in) [N, N m]
    limit_scale: float  # uniform scaling by the speed and joint velocity limits, 1 = inactive
    top_residual: float  # residual of the highest priority level (units of its tasks)
    damping: float  # largest damping the solver applied (0 away from singularities)
    plate_deflection: float  # downward deflection of the plate from rest, with q_true [m]
    twist_cmd: Vector  # (6,) commanded tcp twist J(q) qd_cmd, world axes [m/s, rad/s]
    twist: Vector  # (6,) measured tcp twist J(q) qd [m/s, rad/s]
    watched: bool  # an observed skill (see Runtime.watch) was active in this tick


def _dtype(nq: int) -> np.dtype:
    return np.dtype(
        [
            ("seq", np.int64),
            ("t", np.float64),
            ("tick_us", np.float64),
            ("q", np.float64, (nq,)),
            ("qd", np.float64, (nq,)),
            ("q_true", np.float64, (nq,)),
            ("qd_cmd", np.float64, (nq,)),
            ("tcp_position", np.float64, (3,)),
            ("tcp_rotation", np.float64, (3, 3)),
            ("wrench", np.float64, (6,)),
            ("limit_scale", np.float64),
            ("top_residual", np.float64),
            ("damping", np.float64),
            ("plate_deflection", np.float64),
            ("twist_cmd", np.float64, (6,)),
            ("twist", np.float64, (6,)),
            ("watched", np.bool_),
        ]
    )


class TelemetryRing:
    def __init__(self, nq: int, capacity: int = 8192) -> None:
        if capacity < 2:
            raise ValueError(f"capacity must be >= 2, got {capacity}")
        self.capacity = capacity
        self._buf = np.zeros(capacity, dtype=_dtype(nq))
        self._count = 0  # samples written in total
        self._lock = threading.Lock()

    def append(self, s: Sample) -> None:
        row = (
            s.seq, s.t, s.tick_us, s.q, s.qd, s.q_true, s.qd_cmd,
            s.tcp_position, s.tcp_rotation, s.wrench, s.limit_scale, s.top_residual, s.damping,
            s.plate_deflection, s.twist_cmd, s.twist, s.watched,
        )  # fmt: skip
        with self._lock:
            self._buf[self._count % self.capacity] = row
            self._count += 1

    @property
    def count(self) -> int:
        return self._count

    def latest(self) -> Sample | None:
        with self._lock:
            if self._count == 0:
                return None
            row = self._buf[(self._count - 1) % self.capacity].copy()
        return _to_sample(row)

    def since(self, count: int) -> tuple[np.ndarray, int]:
        """Rows written after the first ``count`` samples (at most ``capacity``), oldest first,
        as a structured array copy, and the new count to pass next time."""
        with self._lock:
            total = self._count
            start = max(count, total - self.capacity)
            idx = np.arange(start, total) % self.capacity
            rows = self._buf[idx].copy()
        return rows, total


def _to_sample(row: np.void) -> Sample:
    return Sample(
        seq=int(row["seq"]),
        t=float(row["t"]),
        tick_us=float(row["tick_us"]),
        q=np.array(row["q"]),
        qd=np.array(row["qd"]),
        q_true=np.array(row["q_true"]),
        qd_cmd=np.array(row["qd_cmd"]),
        tcp_position=np.array(row["tcp_position"]),
        tcp_rotation=np.array(row["tcp_rotation"]),
        wrench=np.array(row["wrench"]),
        limit_scale=float(row["limit_scale"]),
        top_residual=float(row["top_residual"]),
        damping=float(row["damping"]),
        plate_deflection=float(row["plate_deflection"]),
        twist_cmd=np.array(row["twist_cmd"]),
        twist=np.array(row["twist"]),
        watched=bool(row["watched"]),
    )
