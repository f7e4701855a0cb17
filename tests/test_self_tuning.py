"""The self-tuning loop runs unattended: repeated moves are identified, a controller is
synthesized in a worker process and used by the next moves, and each success lowers the
model error threshold by 25 %."""

from __future__ import annotations

import itertools
from pathlib import Path

import pytest
import yaml

from controlcore.identification.job import IdentificationJob, IdentificationSpec
from controlcore.runtime import RunStatus, Runtime
from controlcore.runtime.tuning import TuningHost
from controlcore.skills.document import ProgramDocument
from controlcore.synthesis.service import SynthesisService
from controlcore.synthesis.store import JsonControllerStore

PROGRAM = Path(__file__).resolve().parent.parent / "skill_library/programs/self_tuning.yaml"


def move_times(events: list[dict[str, object]]) -> list[tuple[float, float]]:
    """(end, duration) of the up and down moves, from the program's state changes."""
    moves = ("states.up", "states.down")
    ends = [float(str(e["t"])) for e in events
            if e["event"] == "done" and str(e["path"]).endswith(moves)]  # fmt: skip
    return [(b, b - a) for a, b in itertools.pairwise(ends)]


def test_from_a_random_model_to_a_synthesized_controller(tmp_path: Path) -> None:
    doc = yaml.safe_load(PROGRAM.read_text())
    doc["root"]["values"]["seconds"] = 30.0
    runtime = Runtime("ur5")
    with SynthesisService(JsonControllerStore(tmp_path)) as service:
        host = TuningHost(runtime, service)
        spec = IdentificationSpec(model="z", watch="up_and_down", speed_scale=0.2, seed=7)
        host.identify(IdentificationJob(spec, runtime.dt))
        run_id = runtime.submit(ProgramDocument.model_validate(doc)).id
        while not runtime.run(run_id).status.final:
            for _ in range(12):
                runtime.step()
            host.poll()
            host.wait()  # unpaced: let the worker keep up with the simulated robot
        record = runtime.run(run_id)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    done = [t for t in host.tunings if t.state == "succeeded"]
    assert done, [t.error for t in host.tunings]
    assert [t.threshold for t in done] == pytest.approx(
        [0.004 * 0.75 ** (k + 1) for k in range(len(done))]
    )
    assert runtime.board.controller("z_position") is not None
    first = next(float(e["t"]) for e in record.events if e["event"] == "synthesized")
    moves = move_times(record.events)
    before = [d for end, d in moves if end < first]
    after = [d for end, d in moves if end > first + 2.0]  # entered with the ARF loaded
    assert before and after
    assert max(after) < 0.9 * min(before)  # every move with the ARF beats the proportional ones
