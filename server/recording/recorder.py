"""The recorder: copies the telemetry ring into per-run recording files, off the control thread.

It runs on the records thread (``server.records``), reading the rows written since its last
read (``TelemetryRing.since``, a copy that never stalls the writer). While a run is
captured its rows go to ``recordings/<run_id>.part`` as they arrive, so memory stays bounded
however long the run; when the run ends the part file becomes the run's ``.npz`` recording.
If the ring wraps before the recorder reads it (a stalled records thread), the missed ticks
are recorded as gaps, never invented.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from dataclasses import dataclass, field
from io import BufferedWriter
from pathlib import Path

import numpy as np

from controlcore.runtime.run import RunRecord
from controlcore.runtime.runtime import Runtime
from controlcore.sensing.tool_gravity import GRAVITY
from server.recording.recording import BandSamples, Recording, find_gaps
from server.remote import RemoteRuntime

log = logging.getLogger(__name__)

DRAIN_TIMEOUT = 1.0  # wall clock [s] to wait for a finished run's last ticks to be read


@dataclass
class _Capture:
    run_id: str
    started_at: float
    path: Path
    file: BufferedWriter
    bands: list[tuple[float, str, float, float, float]] = field(default_factory=list)


class Recorder:
    def __init__(self, directory: Path, keep_recent: int = 8192) -> None:
        """directory: where recordings go; keep_recent: rows kept between captures, so a run
        that started before it was noticed is recorded from its first tick."""
        self.directory = directory
        directory.mkdir(parents=True, exist_ok=True)
        self.keep_recent = keep_recent
        self._runtime: Runtime | RemoteRuntime | None = None
        self._count = 0
        self._last_t = -np.inf
        self._recent: deque[np.ndarray] = deque()
        self._recent_rows = 0
        self._capture: _Capture | None = None
        self._dtype: np.dtype | None = None  # of the ring's rows

    def path(self, run_id: str) -> Path:
        return self.directory / f"{run_id}.npz"

    def poll(self, runtime: Runtime | RemoteRuntime) -> None:
        """Read the ring's new rows (records thread only)."""
        if runtime is not self._runtime:  # a new cell: from the oldest row its ring holds
            self._discard()
            self._runtime, self._count, self._last_t = runtime, 0, -np.inf
            self._recent.clear()
            self._recent_rows = 0
        rows, self._count = runtime.telemetry.since(self._count)
        self._dtype = rows.dtype
        if len(rows) == 0:
            return
        self._last_t = float(rows["t"][-1])
        capture = self._capture
        if capture is not None:
            rows.tofile(capture.file)
            view = runtime.active_view()  # the bands of one run, read together
            if view is not None and view.run_id == capture.run_id:
                for path, band in view.bands:
                    capture.bands.append((self._last_t, path, float(band["error"]),
                                          float(band["lower"]), float(band["upper"])))  # fmt: skip
        self._recent.append(rows)
        self._recent_rows += len(rows)
        while self._recent_rows - len(self._recent[0]) >= self.keep_recent:
            self._recent_rows -= len(self._recent.popleft())

    def begin(self, run_id: str, started_at: float) -> None:
        """Capture the run that started at simulated time ``started_at`` (from its first
        tick, if still among the recent rows)."""
        self._discard()
        path = self.directory / f"{run_id}.part"
        capture = _Capture(run_id, started_at, path, path.open("wb"))
        for rows in self._recent:
            rows[rows["t"] >= started_at].tofile(capture.file)
        self._capture = capture

    def finish(self, runtime: Runtime | RemoteRuntime, record: RunRecord) -> Recording | None:
        """Close the capture of the ended run ``record`` and write its recording; None if the
        run never started."""
        if record.started_at is None or record.ended_at is None:
            if self._capture is not None and self._capture.run_id == record.id:
                self._discard()
            return None
        if self._capture is None or self._capture.run_id != record.id:
            self.begin(record.id, record.started_at)
        deadline = time.monotonic() + DRAIN_TIMEOUT
        while self._last_t < record.ended_at and time.monotonic() < deadline:
            time.sleep(0.002)  # the last tick's row is written right after the run ends
            self.poll(runtime)
        capture = self._capture
        if capture is None or self._dtype is None:  # the cell changed while draining
            return None
        self._capture = None
        capture.file.close()
        rows = np.fromfile(capture.path, dtype=self._dtype)
        capture.path.unlink()
        t = rows["t"]
        rows = rows[(t >= record.started_at) & (t <= record.ended_at)]
        recording = Recording(
            record.id, rows, self._contact_force(runtime, rows), _bands(capture.bands),
            find_gaps(rows["t"], rows["seq"], record.started_at, record.ended_at, runtime.dt),
            runtime.dt,
        )  # fmt: skip
        recording.save(self.path(record.id))
        return recording

    @staticmethod
    def _contact_force(runtime: Runtime | RemoteRuntime, rows: np.ndarray) -> np.ndarray:
        """World-axes contact force of each row: the tared sensor force turned to world axes
        less the tool's weight (as ``ToolGravity.contact``, vectorized; sensor axes are the
        tool centre point's)."""
        force = np.einsum("nij,nj->ni", rows["tcp_rotation"], rows["wrench"][:, :3])
        return force - runtime.tool_gravity.mass * GRAVITY

    def _discard(self) -> None:
        capture, self._capture = self._capture, None
        if capture is not None:
            capture.file.close()
            capture.path.unlink(missing_ok=True)

    def close(self) -> None:
        """Stop capturing (the part file of an unfinished run stays for inspection)."""
        if self._capture is not None:
            self._capture.file.close()
            self._capture = None


def _bands(samples: list[tuple[float, str, float, float, float]]) -> BandSamples:
    if not samples:
        return BandSamples.empty()
    t, path, error, lower, upper = zip(*samples, strict=True)
    return BandSamples(np.array(t), np.array(path), np.array(error), np.array(lower),
                       np.array(upper))  # fmt: skip
