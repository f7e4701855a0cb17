"""The quality record of a finished run: what an MES keeps per part.

Outcome and cycle time come from the run record; the peak contact force from the run's
full-rate recording (world axes, the tool's weight removed); band compliance per PPC force
constraint from two sources: the violations (ticks on which the force error left its band,
i.e. the PPC time-shift and lower-gain safeguards fired) are exact, from the run's
``force_events``; the fraction of time inside the band is estimated from the band states the
recorder sampled while the run was active (every few tens of milliseconds of wall clock),
counted from the first sample inside the band on.
"""

from __future__ import annotations

import time
from typing import Any, Literal

import numpy as np
from pydantic import BaseModel, Field

from controlcore.runtime.run import RunRecord, RunStatus
from controlcore.skills.executor import MAX_FORCE_EVENTS
from server.recording.recording import BandSamples, Recording, RecordingInfo

VIOLATIONS = ("time_shift", "lower_a")  # safeguards that fire when the error is outside


class PeakForce(BaseModel):
    magnitude: float = Field(description="largest contact force magnitude [N]")
    x: float = Field(description="largest |force| along world x [N]")
    y: float = Field(description="largest |force| along world y [N]")
    z: float = Field(description="largest |force| along world z [N]")


class BandCompliance(BaseModel):
    path: str = Field(description="program path of the force constraint")
    samples: int = Field(description="band states sampled while it was active")
    inside_fraction: float | None = Field(
        description="fraction of the samples with the error strictly inside the band, from "
        "the first one inside on; None without samples"
    )
    violations: int = Field(description="control ticks on which the error left the band")
    safeguards: dict[str, int] = Field(description="activations per PPC safeguard")
    truncated: bool = Field(description="the run's safeguard log was full; counts are lower bounds")


class QualityRecord(BaseModel):
    run_id: str
    program_name: str | None
    robot: str
    status: RunStatus
    outcome: Literal["pass", "fail"] = Field(description="pass if the run succeeded")
    reason: str
    cycle_time: float | None = Field(description="simulated run time [s]")
    peak_force: PeakForce | None = Field(description="None without a recording")
    band_compliance: float | None = Field(
        description="the smallest inside fraction over the force constraints; None if there "
        "were none"
    )
    bands: list[BandCompliance]
    events: list[dict[str, Any]] = Field(description="the program's events, in order")
    recording: RecordingInfo | None
    assessed_at: float = Field(description="wall clock [s since epoch]")


def peak_force(contact_force: np.ndarray) -> PeakForce | None:
    if len(contact_force) == 0:
        return None
    peaks = np.abs(contact_force).max(axis=0)
    magnitude = float(np.linalg.norm(contact_force, axis=1).max())
    return PeakForce(magnitude=magnitude, x=float(peaks[0]), y=float(peaks[1]), z=float(peaks[2]))


def inside_fraction(bands: BandSamples, path: str) -> tuple[int, float | None]:
    ours = bands.path == path
    inside = (bands.lower[ours] < bands.error[ours]) & (bands.error[ours] < bands.upper[ours])
    if not inside.any():
        return int(ours.sum()), None if not ours.any() else 0.0
    entered = inside[int(np.argmax(inside)) :]
    return int(ours.sum()), float(entered.mean())


def band_compliance(record: RunRecord, bands: BandSamples) -> list[BandCompliance]:
    events = record.force_events
    paths = sorted({str(e["path"]) for e in events} | {str(p) for p in bands.path})
    out = []
    for path in paths:
        ours = [e for e in events if e["path"] == path]
        counts: dict[str, int] = {}
        for e in ours:
            counts[str(e["safeguard"])] = counts.get(str(e["safeguard"]), 0) + 1
        outside = {float(e["t"]) for e in ours if e["safeguard"] in VIOLATIONS}
        samples, fraction = inside_fraction(bands, path)
        out.append(BandCompliance(
            path=path, samples=samples, inside_fraction=fraction, violations=len(outside),
            safeguards=counts, truncated=len(events) >= MAX_FORCE_EVENTS,
        ))  # fmt: skip
    return out


def assess(
    record: RunRecord, program_name: str | None, recording: Recording | None
) -> QualityRecord:
    """The quality record of the ended run ``record``."""
    bands = band_compliance(record, recording.bands if recording else BandSamples.empty())
    fractions = [b.inside_fraction for b in bands if b.inside_fraction is not None]
    return QualityRecord(
        run_id=record.id,
        program_name=program_name,
        robot=record.robot,
        status=record.status,
        outcome="pass" if record.status is RunStatus.SUCCEEDED else "fail",
        reason=record.reason,
        cycle_time=record.duration,
        peak_force=peak_force(recording.contact_force) if recording is not None else None,
        band_compliance=min(fractions) if fractions else None,
        bands=bands,
        events=list(record.events),
        recording=recording.info() if recording is not None else None,
        assessed_at=time.time(),
    )
