"""The recorder reads the telemetry ring off the control thread: every tick of a run, and the
ticks it missed when the ring wrapped before it read it, as gaps."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from controlcore.runtime.runtime import Runtime
from controlcore.skills.document import ProgramDocument
from server.recording.recorder import Recorder
from server.recording.recording import Gap, Recording

HOLD = ProgramDocument.model_validate({
    "name": "hold", "root": {"skill": "hold_for"},
    "skills": [{"name": "hold_for", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
                "monitors": [{"kind": "duration", "event": "held", "seconds": 3.0}],
                "ends_on": ["held"]}],
})  # fmt: skip


@pytest.fixture(scope="module")
def runtime() -> Runtime:
    return Runtime("ur5", telemetry_capacity=64)


def ticks_of(recording: Recording, runtime: Runtime) -> int:
    """Control ticks from the run's first to its last, both included."""
    record = runtime.run(recording.run_id)
    assert record.duration is not None
    return round(record.duration / runtime.dt) + 1


def run_with_polls(runtime: Runtime, recorder: Recorder, every: list[int]) -> Recording:
    """Run HOLD, polling after each number of ticks in ``every`` (then every tick)."""
    recorder.poll(runtime)
    record = runtime.submit(HOLD)
    runtime.step()
    started = runtime.run(record.id)
    assert started.started_at is not None
    recorder.poll(runtime)
    recorder.begin(record.id, started.started_at)  # what the journal does when it sees it run
    for ticks in every:
        for _ in range(ticks):
            runtime.step()
        recorder.poll(runtime)
    while not runtime.run(record.id).status.final:
        runtime.step()
        recorder.poll(runtime)
    recording = recorder.finish(runtime, runtime.run(record.id))
    assert recording is not None
    return recording


def test_a_run_read_in_time_has_every_tick(runtime: Runtime, tmp_path: Path) -> None:
    recording = run_with_polls(runtime, Recorder(tmp_path), [30] * 5)
    assert recording.gaps == []
    assert len(recording.rows) == ticks_of(recording, runtime)
    assert np.all(np.diff(recording.rows["seq"]) == 1)
    assert (tmp_path / f"{recording.run_id}.npz").is_file()
    assert not list(tmp_path.glob("*.part"))  # the capture file is gone
    for row, force in zip(recording.rows[::25], recording.contact_force[::25], strict=True):
        rotation = row["tcp_rotation"]
        expected = rotation @ runtime.tool_gravity.contact(row["wrench"], rotation)[:3]
        assert force == pytest.approx(expected, abs=1e-9)


def test_ticks_lost_to_a_wrapped_ring_are_recorded_as_a_gap(
    runtime: Runtime, tmp_path: Path
) -> None:
    recording = run_with_polls(runtime, Recorder(tmp_path), [20, 200])  # 200 > capacity 64
    assert len(recording.gaps) == 1
    (gap,) = recording.gaps
    assert gap.missing == 200 - 64
    assert len(recording.rows) + gap.missing == ticks_of(recording, runtime)
    assert Recording.load(tmp_path / f"{recording.run_id}.npz").gaps == [gap]


def test_a_run_begun_before_it_was_noticed_is_recorded_from_its_first_tick(
    runtime: Runtime, tmp_path: Path
) -> None:
    recorder = Recorder(tmp_path)
    recorder.poll(runtime)
    record = runtime.submit(HOLD)
    final = runtime.run_until_finished(record.id, 5.0)  # the recorder never saw it running
    for _ in range(3):
        runtime.step()  # idle ticks after the end are not part of the run
        recorder.poll(runtime)
    recording = recorder.finish(runtime, final)
    assert recording is not None and final.started_at is not None
    # the ring (64 rows) held only the run's end when it was first read: the rest is a gap
    assert recording.rows["t"][-1] == pytest.approx(final.ended_at)
    assert len(recording.rows) == 63  # the first read: 63 ticks of the run and one idle tick
    lead = ticks_of(recording, runtime) - 63
    assert recording.gaps == [Gap(after_t=final.started_at - runtime.dt, missing=lead)]
