"""The control process: the runtime and its loop in a process of their own, reached through
the shared telemetry, the shared counters and calls over a pipe."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from controlcore.robots.profile import load_profile
from controlcore.runtime.run import RunStatus
from controlcore.sim.scene import CellSpec
from controlcore.skills.board import ControllerRequest
from controlcore.skills.program import MoveToProgram
from controlcore.skills.prototypes import SkillLibrary
from server.cell_process import CellArgs, ControlProcessError
from server.remote import RemoteRuntime

FAST = 10.0  # simulated seconds per wall-clock second


def cell_args(realtime_factor: float = FAST) -> CellArgs:
    return CellArgs(load_profile("ur5"), CellSpec(), SkillLibrary.load(),
                    realtime_factor=realtime_factor, priority=None)  # fmt: skip


@pytest.fixture(scope="module")
def remote() -> Iterator[RemoteRuntime]:
    runtime = RemoteRuntime(cell_args())
    yield runtime
    runtime.close()


def wait_until(condition: object, timeout: float = 20.0) -> None:
    deadline = time.monotonic() + timeout
    while not condition():  # type: ignore[operator]
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.01)


def up(remote: RemoteRuntime, dz: float) -> MoveToProgram:
    sample = remote.telemetry.latest()
    assert sample is not None
    target = sample.tcp_position + np.array([0.0, 0.0, dz])
    return MoveToProgram.model_validate(
        {"name": "up", "target": {"position": target.tolist()}, "timeout": 10.0}
    )


def test_a_run_submitted_over_the_pipe_moves_the_robot_seen_in_shared_telemetry(
    remote: RemoteRuntime,
) -> None:
    program = up(remote, 0.05)
    start = remote.telemetry.latest()
    assert start is not None
    record = remote.submit(program)
    wait_until(lambda: remote.run(record.id).status.final)
    assert remote.run(record.id).status is RunStatus.SUCCEEDED
    end = remote.telemetry.latest()
    assert end is not None and end.seq > start.seq
    np.testing.assert_allclose(end.tcp_position, program.target.position, atol=2e-3)
    assert end.tcp_position[2] - start.tcp_position[2] == pytest.approx(0.05, abs=2e-3)


def test_the_loop_counters_and_histogram_follow_the_ticks(remote: RemoteRuntime) -> None:
    loop = remote.loop
    ticks, t = loop.ticks, remote.time
    time.sleep(0.3)
    assert loop.ticks > ticks + 10
    assert remote.time > t  # simulated time advances
    counts, total = loop.histogram()
    assert counts == sorted(counts)  # cumulative
    assert counts[-1] == pytest.approx(loop.ticks, abs=2)  # every period counted once
    assert total / counts[-1] == pytest.approx(loop.period, rel=0.5)
    stats = loop.stats()
    assert stats.running and stats.period_p50_ms == pytest.approx(loop.period * 1e3, rel=0.3)


def test_library_errors_cross_the_pipe_whole(remote: RemoteRuntime) -> None:
    with pytest.raises(UnknownNameError) as unknown:
        remote.run("no-such-run")
    assert unknown.value.kind == "run" and unknown.value.name == "no-such-run"
    far = MoveToProgram.model_validate({"target": {"position": [1.5, 0.0, 0.3]}})
    with pytest.raises(ProgramError) as invalid:
        remote.submit(far)
    assert invalid.value.field == "program.target.position" and "reach" in invalid.value.reason
    with pytest.raises(RuntimeStateError, match="not engaged"):
        remote.reset_estop()


def test_only_the_listed_methods_can_be_called(remote: RemoteRuntime) -> None:
    for method in ("step", "_finish", "board._lock", "cell.halt", "__class__"):
        with pytest.raises(ValueError, match="cannot be called"):
            remote.process.call(method)


def test_run_records_are_followed_by_their_changes(remote: RemoteRuntime) -> None:
    before = {r.id: r.status for r in remote.runs()}
    record = remote.submit(up(remote, -0.02))
    wait_until(lambda: remote.run(record.id).status.final)
    after = {r.id: r.status for r in remote.runs()}
    assert after[record.id] is RunStatus.SUCCEEDED
    assert {k: v for k, v in after.items() if k != record.id} == before
    assert list(after)[-1] == record.id  # oldest first


def test_the_board_is_the_control_process_board(remote: RemoteRuntime) -> None:
    board = remote.board
    board.publish_model_error("z", 0.002)
    assert board.model_error("z") == 0.002
    assert board.threshold("z", 0.004) == 0.004
    assert board.lower_threshold("z") == pytest.approx(0.003)
    board.publish_controller("z_position", {"kind": "test"})
    assert board.controller("z_position") == {"kind": "test"}
    request = ControllerRequest("p", "z", "c", 0.2, (0.1, 0.1, 1.0, 10.0), 150.0, 300.0)
    board.request(request)
    assert board.take_requests() == [request] and board.take_requests() == []


def test_estop_engaged_over_the_pipe_faults_the_run_and_refuses_new_ones(
    remote: RemoteRuntime,
) -> None:
    record = remote.submit(up(remote, 0.1))
    wait_until(lambda: remote.run(record.id).status is RunStatus.RUNNING)
    remote.estop("test")
    try:
        wait_until(lambda: remote.run(record.id).status.final)
        assert remote.run(record.id).status is RunStatus.FAULTED
        assert remote.estop_engaged and remote.safety.estop_reason == "test"
        with pytest.raises(RuntimeStateError, match="e-stop"):
            remote.submit(up(remote, 0.01))
    finally:
        remote.reset_estop()
    assert not remote.estop_engaged


def test_a_runtime_that_cannot_be_built_raises_its_error_here() -> None:
    args = cell_args()
    broken = args.profile.model_copy(update={"urdf": "no/such/robot.urdf"})
    with pytest.raises(Exception, match=r"no/such/robot\.urdf"):
        RemoteRuntime(CellArgs(broken, args.cell, args.library, FAST, None))


def test_calls_after_close_are_a_clear_error() -> None:
    runtime = RemoteRuntime(cell_args())
    pid = runtime.process.pid
    runtime.close()
    assert not runtime.process.alive and pid is not None
    with pytest.raises(ControlProcessError, match="ended"):
        runtime.run("x")


PARENT = """
import sys, time
from tests.test_cell_process import cell_args
from server.remote import RemoteRuntime
runtime = RemoteRuntime(cell_args())
print(runtime.process.pid, flush=True)
time.sleep(60)
"""


def test_the_control_process_ends_when_its_server_is_killed() -> None:
    parent = subprocess.Popen([sys.executable, "-c", PARENT], stdout=subprocess.PIPE, text=True)
    try:
        assert parent.stdout is not None
        child = int(parent.stdout.readline())
        os.kill(child, 0)  # running
        parent.send_signal(signal.SIGKILL)
        parent.wait()
        deadline = time.monotonic() + 10.0
        while _alive(child):
            assert time.monotonic() < deadline, "the control process outlived its server"
            time.sleep(0.05)
    finally:
        parent.kill()


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    status = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0]
    return status != "Z"  # a zombie has ended (its parent, the fork server, reaps it later)


def test_the_estop_does_not_wait_for_the_pipe(remote: RemoteRuntime) -> None:
    record = remote.submit(up(remote, 0.1))
    wait_until(lambda: remote.run(record.id).status is RunStatus.RUNNING)
    with remote.process._lock:  # a call in flight, or stuck: the pipe is taken
        started = time.monotonic()
        remote.estop("through shared memory")
        took = time.monotonic() - started
    try:
        wait_until(lambda: remote.run(record.id).status.final)
        assert remote.run(record.id).status is RunStatus.FAULTED
        assert remote.safety.estop_reason == "through shared memory"
        assert took < 1.0
    finally:
        remote.reset_estop()


def test_an_answer_that_comes_too_late_is_not_taken_for_the_next_one(
    remote: RemoteRuntime,
) -> None:
    remote.board.publish_model_error("late", 0.5)
    with remote.process._lock:  # a call whose caller gave up: its answer is still to come
        remote.process._conn.send((10**9, "board.controller", ("none",)))
    assert remote.board.model_error("late") == 0.5  # its own answer, not None
