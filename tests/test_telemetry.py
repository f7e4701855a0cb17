"""The telemetry ring without a lock: a reader in another process, while the writer laps it
many times over, only ever gets whole rows, in order."""

from __future__ import annotations

import multiprocessing
import time
from typing import Any

import numpy as np
import pytest

from controlcore.runtime.telemetry import Sample, TelemetryRing

NQ, CAPACITY = 6, 8  # a small ring, so the writer overwrites what the reader is copying


def sample(seq: int) -> Sample:
    """Every field a function of ``seq``: a row mixing two samples shows."""
    v = float(seq)
    return Sample(
        seq, v, v, v, np.full(NQ, v), np.full(NQ, v), np.full(NQ, v), np.full(NQ, v),
        np.full(3, v), np.full((3, 3), v), np.full(6, v), v, v, v, v, np.full(6, v),
        np.full(6, v), seq % 2 == 0,
    )  # fmt: skip


def write(memory: Any, seconds: float) -> None:
    ring = TelemetryRing(NQ, CAPACITY, memoryview(memory))
    end, seq = time.monotonic() + seconds, 0
    while time.monotonic() < end:
        seq += 1
        ring.append(sample(seq))


def test_a_reader_in_another_process_gets_whole_rows_in_order() -> None:
    context = multiprocessing.get_context("spawn")
    memory = context.RawArray("B", TelemetryRing.nbytes(NQ, CAPACITY))
    ring = TelemetryRing(NQ, CAPACITY, memoryview(memory))
    writer = context.Process(target=write, args=(memory, 2.0))
    writer.start()
    reads = rows_seen = 0
    count = 0
    try:
        while writer.is_alive() or reads == 0:
            rows, count = ring.since(count)
            reads += 1
            rows_seen += rows.size
            if rows.size:
                seq = rows["seq"].astype(float)
                assert np.all(np.diff(seq) == 1), "rows out of order"
                for name in ("t", "wall", "q", "tcp_rotation", "twist", "wrench"):
                    values = rows[name].reshape(rows.size, -1)
                    assert np.all(values == seq[:, None]), f"{name} of another sample"
                assert np.all(rows["watched"] == (rows["seq"] % 2 == 0))
            latest = ring.latest()
            if latest is not None:
                assert latest.t == latest.seq and np.all(latest.q == latest.seq)
    finally:
        writer.join(10.0)
    assert ring.count > 100 * CAPACITY  # lapped many times while read
    assert reads > 100 and rows_seen > 0


def test_the_ring_keeps_its_capacity_and_rejects_a_short_buffer() -> None:
    ring = TelemetryRing(NQ, CAPACITY)
    for seq in range(1, 21):
        ring.append(sample(seq))
    rows, count = ring.since(0)
    assert count == 20 and rows["seq"].tolist() == list(range(13, 21))
    with pytest.raises(ValueError, match="needs"):
        TelemetryRing(NQ, CAPACITY, memoryview(bytearray(100)))
