"""The runtime unpaced: move-to programs converge on every robot; stop, queue and errors."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from controlcore.robots import TCP_FRAME, load_profile
from controlcore.runtime import RunStatus, Runtime, TelemetryRing
from controlcore.skills import MoveToProgram
from tests.conftest import ROBOTS

TARGET = {"position": [0.45, 0.1, 0.25], "rpy": [np.pi, 0.0, 0.0]}


def move(**fields: object) -> MoveToProgram:
    return MoveToProgram.model_validate({"target": TARGET, **fields})


@pytest.fixture(scope="module", params=ROBOTS)
def runtime(request: pytest.FixtureRequest) -> Runtime:
    return Runtime(request.param)


def test_move_to_converges_to_the_target(runtime: Runtime) -> None:
    program = move()
    record = runtime.run_until_finished(runtime.submit(program).id, max_time=15.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    # the measured pose is within tolerance, and so is the simulator's own tool site
    position, rotation = runtime.cell.true_tcp_pose()
    target = pin.SE3(pin.rpy.rpyToMatrix(*TARGET["rpy"]), np.array(TARGET["position"]))
    assert np.linalg.norm(position - target.translation) < 2 * program.tolerance.position
    assert (
        np.linalg.norm(pin.log3(rotation @ target.rotation.T)) < 2 * program.tolerance.orientation
    )
    assert record.duration is not None and record.duration < 6.0


@pytest.mark.parametrize("name", ROBOTS)
def test_commanded_joint_velocities_stay_within_limits(name: str) -> None:
    profile = load_profile(name)
    slow = profile.model_copy(update={"joint_velocity_limits": [0.4] * len(profile.home)})
    runtime = Runtime(slow)
    program = MoveToProgram.model_validate(
        {"target": {"position": [0.3, -0.3, 0.35]}, "max_speed": profile.max_tool_speed,
         "gain": 8.0}
    )  # fmt: skip
    record = runtime.run_until_finished(runtime.submit(program).id, max_time=15.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    rows, _ = runtime.telemetry.since(0)
    assert np.all(np.abs(rows["qd_cmd"]) <= 0.4 * (1 + 1e-9))
    assert rows["limit_scale"].min() < 0.5  # the limit was active in this run


def test_stop_ends_the_active_run(runtime: Runtime) -> None:
    far = MoveToProgram.model_validate(
        {"target": {"position": [0.3, 0.35, 0.4]}, "max_speed": 0.05}
    )
    run_id = runtime.submit(far).id
    for _ in range(20):
        runtime.step()
    assert runtime.run(run_id).status is RunStatus.RUNNING
    runtime.stop(run_id)
    runtime.step()
    record = runtime.run(run_id)
    assert record.status is RunStatus.STOPPED
    assert runtime.active_run_id is None


def test_runs_wait_in_a_queue_and_run_in_order(runtime: Runtime) -> None:
    first = runtime.submit(move()).id
    second = runtime.submit(move(name="second")).id
    runtime.step()
    assert runtime.run(first).status is RunStatus.RUNNING
    assert runtime.run(second).status is RunStatus.QUEUED
    runtime.stop(second)
    runtime.run_until_finished(first, max_time=15.0)
    assert runtime.run(second).status is RunStatus.STOPPED


def test_unreachable_target_is_rejected_before_anything_moves(runtime: Runtime) -> None:
    before = len(runtime.runs())
    with pytest.raises(ProgramError) as info:
        runtime.submit(MoveToProgram.model_validate({"target": {"position": [1.5, 0.0, 0.3]}}))
    assert info.value.field == "program.target.position"
    assert "reach" in info.value.reason
    with pytest.raises(ProgramError, match="below the table"):
        runtime.submit(MoveToProgram.model_validate({"target": {"position": [0.4, 0.3, -0.1]}}))
    with pytest.raises(ProgramError, match="inside the plate"):
        runtime.submit(MoveToProgram.model_validate({"target": {"position": [0.45, 0.0, 0.05]}}))
    with pytest.raises(ProgramError, match="base axis"):
        runtime.submit(MoveToProgram.model_validate({"target": {"position": [0.0, 0.05, 0.3]}}))
    too_fast = {"target": TARGET, "max_speed": runtime.profile.max_tool_speed + 0.1}
    with pytest.raises(ProgramError) as speed:
        runtime.submit(MoveToProgram.model_validate(too_fast))
    assert speed.value.field == "program.max_speed"
    assert len(runtime.runs()) == before


def test_an_ended_run_cannot_be_stopped(runtime: Runtime) -> None:
    record = runtime.run_until_finished(runtime.submit(move()).id, max_time=15.0)
    with pytest.raises(RuntimeStateError, match="already ended"):
        runtime.stop(record.id)


def test_unknown_run_is_a_clear_error(runtime: Runtime) -> None:
    with pytest.raises(UnknownNameError, match="unknown run 'nope'"):
        runtime.run("nope")


def test_telemetry_pose_is_the_pinocchio_pose_of_the_measured_q(runtime: Runtime) -> None:
    runtime.step()
    sample = runtime.telemetry.latest()
    assert sample is not None
    pose = runtime.kinematics.forward(sample.q, TCP_FRAME)
    np.testing.assert_allclose(sample.tcp_position, pose.translation, atol=1e-12)


def test_telemetry_ring_keeps_the_newest_samples_in_order() -> None:
    runtime = Runtime("ur5", telemetry_capacity=16)
    for _ in range(40):
        runtime.step()
    rows, count = runtime.telemetry.since(0)
    assert count == 40
    assert list(rows["seq"]) == list(range(25, 41))
    newer, count2 = runtime.telemetry.since(count)
    assert len(newer) == 0 and count2 == 40
    with pytest.raises(ValueError, match="capacity"):
        TelemetryRing(6, capacity=1)
