"""A run's full-rate telemetry as a file: ``recordings/<run_id>.npz`` in the data directory.

It holds every control tick of the run (the telemetry ring's rows, see
``controlcore.runtime.telemetry``), the contact force in world axes computed from the tared
wrench (the tool's weight removed), the PPC band states sampled while the run was active, and
the gaps: ticks the recorder missed because the ring wrapped before it read them.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray
from pydantic import BaseModel, Field


class Gap(BaseModel):
    after_t: float = Field(description="simulated time of the last recorded tick before [s]")
    missing: int = Field(description="control ticks not recorded")


class RecordingInfo(BaseModel):
    run_id: str
    samples: int = Field(description="control ticks recorded")
    t_start: float | None = Field(description="simulated time of the first tick [s]")
    t_end: float | None = Field(description="simulated time of the last tick [s]")
    control_period: float = Field(description="[s]")
    gaps: list[Gap] = Field(description="ticks missed because the ring wrapped before it was read")
    band_samples: int = Field(description="PPC band states sampled while the run was active")


@dataclass(frozen=True)
class BandSamples:
    t: NDArray[np.float64]  # simulated time of the sample [s], shape (n,)
    path: NDArray[np.str_]  # the force constraint's program path, shape (n,)
    error: NDArray[np.float64]  # force error [N]
    lower: NDArray[np.float64]  # band bounds [N]
    upper: NDArray[np.float64]

    @staticmethod
    def empty() -> BandSamples:
        z = np.zeros(0)
        return BandSamples(z, np.zeros(0, dtype="U1"), z, z, z)


@dataclass(frozen=True)
class Recording:
    run_id: str
    rows: np.ndarray  # structured, the telemetry ring's dtype, shape (n,)
    contact_force: NDArray[np.float64]  # world axes, tool weight removed [N], shape (n, 3)
    bands: BandSamples
    gaps: list[Gap]
    control_period: float  # [s]

    def info(self) -> RecordingInfo:
        t = self.rows["t"]
        return RecordingInfo(
            run_id=self.run_id,
            samples=len(self.rows),
            t_start=float(t[0]) if len(t) else None,
            t_end=float(t[-1]) if len(t) else None,
            control_period=self.control_period,
            gaps=self.gaps,
            band_samples=len(self.bands.t),
        )

    def save(self, path: Path) -> None:
        """Write atomically (a reader never sees half a file)."""
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_suffix(".tmp.npz")
        b = self.bands
        np.savez(
            tmp, rows=self.rows, contact_force=self.contact_force, band_t=b.t,
            band_path=b.path, band_error=b.error, band_lower=b.lower, band_upper=b.upper,
            gap_after_t=np.array([g.after_t for g in self.gaps]),
            gap_missing=np.array([g.missing for g in self.gaps], dtype=np.int64),
            control_period=np.array(self.control_period), run_id=np.array(self.run_id),
        )  # fmt: skip
        os.replace(tmp, path)

    @staticmethod
    def load(path: Path) -> Recording:
        with np.load(path) as f:
            gaps = [Gap(after_t=float(t), missing=int(n))
                    for t, n in zip(f["gap_after_t"], f["gap_missing"], strict=True)]  # fmt: skip
            bands = BandSamples(f["band_t"], f["band_path"], f["band_error"], f["band_lower"],
                                f["band_upper"])  # fmt: skip
            return Recording(str(f["run_id"]), f["rows"], f["contact_force"], bands, gaps,
                             float(f["control_period"]))  # fmt: skip


def find_gaps(t: NDArray[np.float64], seq: NDArray[np.int64], start: float, end: float,
              dt: float) -> list[Gap]:  # fmt: skip
    """Missed ticks between ``start`` and ``end`` (simulated times of the run's first and
    last tick): before the first row, at jumps of the tick counter, after the last row."""
    if len(t) == 0:
        return [Gap(after_t=start, missing=round((end - start) / dt) + 1)]
    gaps = []
    lead = round((t[0] - start) / dt)
    if lead > 0:
        gaps.append(Gap(after_t=start - dt, missing=lead))
    for i in np.flatnonzero(np.diff(seq) > 1):
        gaps.append(Gap(after_t=float(t[i]), missing=int(seq[i + 1] - seq[i] - 1)))
    tail = round((end - t[-1]) / dt)
    if tail > 0:
        gaps.append(Gap(after_t=float(t[-1]), missing=tail))
    return gaps
