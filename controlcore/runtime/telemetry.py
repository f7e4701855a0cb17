"""Telemetry ring buffer: the control tick writes one sample per cycle, readers take copies.

There is one writer and no lock: the writer fills a row, then advances the count; a reader
copies the rows the count names, then reads the count again and drops any row the writer may
have begun to overwrite meanwhile. So a reader never stalls the tick, and the ring can live in
memory shared with other processes (``buffer``), which read it the same way.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class Sample(NamedTuple):
    seq: int  # tick counter since the runtime started
    t: float  # simulated time [s]
    wall: float  # wall clock when the tick started [s since epoch]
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
            ("wall", np.float64),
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


HEADER_BYTES = 64  # the count (int64), padded so the rows start on a cache line


class TelemetryRing:
    def __init__(self, nq: int, capacity: int = 8192, buffer: memoryview | None = None) -> None:
        """``buffer``: memory of at least :meth:`nbytes` to lay the ring over (zeroed), e.g. a
        ``multiprocessing.RawArray`` shared with readers in other processes; by default the
        ring allocates its own."""
        if capacity < 2:
            raise ValueError(f"capacity must be >= 2, got {capacity}")
        self.capacity = capacity
        self._slots = capacity + 1  # one more than kept: the slot the writer fills next
        size = self.nbytes(nq, capacity)
        raw = np.zeros(size, np.uint8) if buffer is None else np.frombuffer(buffer, np.uint8)
        if raw.size < size:
            raise ValueError(f"buffer holds {raw.size} bytes, the ring needs {size}")
        self._count_cell = raw[:8].view(np.int64)  # samples written in total
        self._buf = raw[HEADER_BYTES:size].view(_dtype(nq))

    @staticmethod
    def nbytes(nq: int, capacity: int) -> int:
        return HEADER_BYTES + (capacity + 1) * _dtype(nq).itemsize

    def append(self, s: Sample) -> None:
        """Write one sample (the one writer only)."""
        row = (
            s.seq, s.t, s.wall, s.tick_us, s.q, s.qd, s.q_true, s.qd_cmd,
            s.tcp_position, s.tcp_rotation, s.wrench, s.limit_scale, s.top_residual, s.damping,
            s.plate_deflection, s.twist_cmd, s.twist, s.watched,
        )  # fmt: skip
        count = int(self._count_cell[0])
        self._buf[count % self._slots] = row
        self._count_cell[0] = count + 1  # the row is complete before readers may take it

    @property
    def count(self) -> int:
        return int(self._count_cell[0])

    def latest(self) -> Sample | None:
        rows, _ = self._copy(max(self.count - 1, 0))
        return _to_sample(rows[-1]) if rows.size else None

    def since(self, count: int) -> tuple[np.ndarray, int]:
        """Rows written after the first ``count`` samples (at most ``capacity``), oldest first,
        as a structured array copy, and the new count to pass next time."""
        return self._copy(count)

    def _copy(self, count: int) -> tuple[np.ndarray, int]:
        total = self.count
        start = max(count, total - self.capacity)
        rows = self._buf[np.arange(start, total) % self._slots]  # a copy
        # the writer may have begun row ``after`` meanwhile, in the slot of row after - slots
        after = self.count
        valid = max(start, after + 1 - self._slots)
        return rows[valid - start :], total


def _to_sample(row: np.void) -> Sample:
    return Sample(
        seq=int(row["seq"]),
        t=float(row["t"]),
        wall=float(row["wall"]),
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
