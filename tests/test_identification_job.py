"""Identification in the loop: the reference plant converges to its true poles; in the
simulated cell a job fed from telemetry identifies the tool's velocity response on one axis,
only while the observed skill runs, and a program ends on ``model_error_below``."""

from __future__ import annotations

import math

import pytest

from controlcore.errors import ConfigurationError, ProgramError
from controlcore.identification import ConvergenceMonitor, IdentifyingEKF, IEKFSettings
from controlcore.identification import reference as ref
from controlcore.identification.job import IdentificationJob, IdentificationSpec
from controlcore.runtime import RunStatus, Runtime
from controlcore.skills.document import ProgramDocument
from controlcore.skills.plan import plan_program
from controlcore.skills.prototypes import SkillLibrary


def test_the_reference_plant_is_identified_from_a_poor_start() -> None:
    rate = 125.0
    ekf = IdentifyingEKF(ref.START, 1.0 / rate, IEKFSettings(rho=0.5))
    monitor = ConvergenceMonitor(ekf, window=round(10 * rate))
    for t, u, y in ref.samples(rate, 120.0):
        monitor.add(ekf.update(u, y, t))
    reading = monitor.evaluate(120.0)
    (s, w), s_true = ekf.model().pairs[0], ref.true_pair()
    assert w == pytest.approx(s_true[1], rel=0.01)  # the resonance to 1 %
    assert s == pytest.approx(s_true[0], abs=0.005)  # its decay rate to 0.005 / s
    assert ekf.model().dc_gain() == pytest.approx(ref.GAIN, rel=0.02)
    assert reading.error < 1e-3  # output error, for outputs of order one


EXCITE = {
    "name": "excite_z",
    "kind": "concurrency",
    "children": [
        {
            "skill": "excite",
            "priority": 0,
            "values": {"axis": "z", "speed": 0.05, "min_hold": 0.2, "max_hold": 0.8},
        },
        {"skill": "hold_pose", "priority": 1},
    ],
    "monitors": [
        {"kind": "model_error_below", "event": "model_ok", "model": "z", "threshold": 0.0006},
        {"kind": "duration", "event": "too_long", "seconds": 90.0},
    ],
    "ends_on": ["model_ok"],
    "fails_on": ["too_long"],
}
JOB = {
    "name": "identify",
    "kind": "sequence",
    "children": [
        {"skill": "move_to", "values": {"position": [0.45, 0.0, 0.25]}},
        {"skill": "excite_z"},
    ],
}
PROGRAM = {"name": "identify z", "skills": [EXCITE, JOB], "root": {"skill": "identify"}}


def test_a_program_excites_until_the_identified_model_is_good_enough() -> None:
    runtime = Runtime("ur5")
    runtime.watch("excite_z")
    job = IdentificationJob(IdentificationSpec(model="z", axis="z"), runtime.dt)
    run_id = runtime.submit(ProgramDocument.model_validate(PROGRAM)).id
    while not runtime.run(run_id).status.final:
        for _ in range(25):  # a reader a few times a second of simulated time
            runtime.step()
        job.poll(runtime)
    record = runtime.run(run_id)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    assert ("program.root.children[1]", "model_ok") in [
        (e["path"], e["event"]) for e in record.events
    ]
    state = job.state(history=True)
    rows, _ = runtime.telemetry.since(0)
    assert state.samples == int(rows["watched"].sum())  # only the excitation's samples
    assert state.resets == 1  # the model states start from zero when the skill is entered
    assert state.missed == 0
    assert runtime.board.model_errors()["z"] <= 0.0006
    model = state.best
    assert model is not None
    # the UR5 profile's servo: 8 Hz, damping 0.6 (the identified pair also covers the delay)
    (s, w) = model.pairs[0]
    assert math.hypot(s, w) == pytest.approx(2 * math.pi * 8.0, rel=0.15)
    assert model.dc_gain() == pytest.approx(1.0, abs=0.05)  # commanded speed is reached
    errors = [r.error for r in state.history]
    assert errors[-1] < 0.2 * max(errors)  # and the error fell on the way


def test_watched_samples_follow_the_observed_skill() -> None:
    runtime = Runtime("ur5")
    runtime.watch("move_to")
    root = {"skill": "move_to", "values": {"position": [0.45, 0.0, 0.3]}}
    move = ProgramDocument.model_validate({"name": "m", "root": root})
    record = runtime.run_until_finished(runtime.submit(move).id, 10.0)
    rows, _ = runtime.telemetry.since(0)
    watched = rows["t"][rows["watched"]]
    assert record.started_at is not None and record.ended_at is not None
    assert watched.size > 10
    assert watched.min() >= record.started_at and watched.max() <= record.ended_at


def test_model_error_monitors_and_specs_are_checked() -> None:
    bad = {**EXCITE, "monitors": [{"kind": "model_error_below", "event": "ok", "threshold": 0.1}]}
    doc = ProgramDocument.model_validate(
        {"name": "x", "skills": [bad], "root": {"skill": "excite_z"}}
    )
    with pytest.raises(
        ProgramError, match=r"monitors\[0\].model: a model_error_below monitor needs"
    ):
        plan_program(doc, SkillLibrary.load(), ["world"])
    with pytest.raises(ConfigurationError, match=r"identification\.axis"):
        IdentificationSpec(axis="q")
    with pytest.raises(ConfigurationError, match=r"identification\.time_scale"):
        IdentificationSpec(time_scale=0.0)
    with pytest.raises(ConfigurationError, match=r"identification\.initial"):
        IdentificationSpec(pairs=2, initial=ref.START)


def test_the_reference_plant_under_output_noise_of_sigma_half() -> None:
    rate = 125.0
    # slow parameter noise for noisy data; the feedthrough of a velocity response is zero
    settings = IEKFSettings(rho=1e-3, measurement_noise=0.25, estimate_feedthrough=False)
    ekf = IdentifyingEKF(ref.START, 1.0 / rate, settings)
    for t, u, y in ref.samples(rate, 600.0, noise=0.5):
        ekf.update(u, y, t)
    (s, w), s_true = ekf.model().pairs[0], ref.true_pair()
    assert w == pytest.approx(s_true[1], rel=0.03)  # the resonance is found
    assert abs(s - s_true[0]) < 0.05  # its decay rate to 0.05 / s (true 0.027 / s)
    # (the extra real pole is not determined by such data, nor, with it, the static gain)
