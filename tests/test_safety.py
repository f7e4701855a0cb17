"""The safety layer ends runs with a fault and a reason, and stops the robot: force limit,
stale sensor data, stalled commands, non-finite controller output, joint and Cartesian
limits, and the e-stop in every state."""

from __future__ import annotations

import math

import numpy as np
import pytest

from controlcore.errors import ConfigurationError, RuntimeStateError
from controlcore.runtime import RunStatus, Runtime
from controlcore.runtime.safety import FaultKind, SafetyConfig
from controlcore.sim.scene import CellSpec, PlateSpec
from controlcore.skills.document import ProgramDocument
from controlcore.skills.executor import ProgramExecutor
from controlcore.skills.nodes import ElementaryNode
from controlcore.skills.program import MoveToProgram

PRESS = {
    "name": "press",
    "kind": "concurrency",
    "children": [
        {"skill": "push", "priority": 0, "values": {"axis": "-z", "force": 45.0}},
        {"skill": "hold_pose", "priority": 1},
    ],
    "monitors": [{"kind": "duration", "event": "held", "seconds": 5.0}],
    "ends_on": ["held"],
}
JOB = {"name": "job", "kind": "sequence", "children": [
    {"skill": "move_to", "values": {"position": [0.45, 0.0, 0.13]}},
    {"skill": "move_into_contact", "values": {"direction": "-z", "speed": 0.02,
                                              "contact_force": 2.0}},
    {"skill": "press"}]}  # fmt: skip
PRESS_45 = ProgramDocument.model_validate({"name": "p", "skills": [PRESS, JOB],
                                           "root": {"skill": "job"}})  # fmt: skip


def move(z: float) -> MoveToProgram:
    return MoveToProgram.model_validate(
        {"kind": "move_to", "target": {"position": [0.45, 0.0, z]}, "max_speed": 0.1}
    )


def tool_speed(runtime: Runtime, last: int) -> float:
    rows, _ = runtime.telemetry.since(0)
    p, t = rows["tcp_position"][-last:], rows["t"][-last:]
    return float(np.linalg.norm(p[-1] - p[0]) / (t[-1] - t[0]))


def steps(runtime: Runtime, n: int) -> None:
    for _ in range(n):
        runtime.step()


def test_force_limit_faults_the_run_and_the_robot_stops_pressing() -> None:
    runtime = Runtime("ur5", CellSpec(plate=PlateSpec(stiffness=10800.0)),
                      safety=SafetyConfig(force_limit=25.0))  # fmt: skip
    record = runtime.run_until_finished(runtime.submit(PRESS_45).id, 40.0)
    assert record.status is RunStatus.FAULTED
    assert record.reason.startswith("force_limit: contact force")
    assert record.events[-1]["event"] == "fault:force_limit"
    [event] = runtime.safety_events()
    assert (event.kind, event.run_id) == (FaultKind.FORCE_LIMIT, record.id)
    steps(runtime, 125)  # one second after the fault
    rows, _ = runtime.telemetry.since(0)
    assert record.ended_at is not None
    after = rows["t"] > record.ended_at + 0.1
    force = rows["plate_deflection"][after] * 10800.0
    assert force.max() < 30.0  # stopped at the limit: it did not go on to 45 N
    assert np.ptp(force[-60:]) < 0.5  # and stands still


def test_a_frozen_sensor_faults_the_run_after_the_watchdog_cycles() -> None:
    runtime = Runtime("ur5", safety=SafetyConfig(watchdog_cycles=5))
    run_id = runtime.submit(move(0.3)).id
    steps(runtime, 20)
    runtime.cell.drop_feedback(50)
    frozen_at = runtime.time
    steps(runtime, 10)
    record = runtime.run(run_id)
    assert record.status is RunStatus.FAULTED
    assert record.reason.startswith("sensor_stale: no new sensor report for 5 cycles")
    # the report before the freeze is the last fresh one; five stale ticks later it faults
    assert record.ended_at is not None and record.ended_at < frozen_at


def test_a_stalled_control_loop_faults_the_run() -> None:
    runtime = Runtime("ur5")
    run_id = runtime.submit(move(0.3)).id
    steps(runtime, 5)
    runtime.report_stall(2 * runtime.dt)  # shorter than the watchdog: nothing happens
    assert runtime.run(run_id).status is RunStatus.RUNNING
    runtime.report_stall(0.1)
    record = runtime.run(run_id)
    assert record.status is RunStatus.FAULTED
    assert record.reason == "command_stale: no new command for 100 ms (12 cycles)"


def test_a_non_finite_controller_output_faults_and_names_the_constraint() -> None:
    class Broken:
        def reset(self) -> None: ...

        def update(self, measurement: np.ndarray, reference: np.ndarray, dt: float) -> np.ndarray:
            return np.full_like(reference, math.nan)

    runtime = Runtime("ur5")
    run_id = runtime.submit(PRESS_45).id
    steps(runtime, 3)
    executor = runtime._active.skill if runtime._active else None
    assert isinstance(executor, ProgramExecutor)
    node = next(n for n in executor.root.active() if isinstance(n, ElementaryNode) and n.skill)
    assert node.skill is not None
    node.skill.constraint.controller = Broken()
    steps(runtime, 2)
    record = runtime.run(run_id)
    assert record.status is RunStatus.FAULTED
    assert record.reason.startswith("non_finite: constraint ")
    assert "commanded [nan" in record.reason


def test_leaving_the_workspace_faults_the_run() -> None:
    runtime = Runtime("ur5", safety=SafetyConfig(workspace_max=(1.0, 1.0, 0.35)))
    record = runtime.run_until_finished(runtime.submit(move(0.45)).id, 10.0)
    assert record.status is RunStatus.FAULTED
    assert record.reason.startswith("workspace: tool centre point")
    z = runtime.telemetry.since(0)[0]["tcp_position"][:, 2]
    assert 0.35 < z.max() < 0.37  # stopped just past the boundary


def test_a_joint_at_its_limit_is_reported_once_and_refuses_to_move() -> None:
    # UR5 joints reach +-2 pi; a 4.8 rad margin puts the home's -pi/2 shoulder at the limit
    runtime = Runtime("ur5", safety=SafetyConfig(joint_margin=4.8))
    steps(runtime, 20)
    [idle] = runtime.safety_events()
    assert idle.kind is FaultKind.JOINT_LIMIT and idle.run_id is None
    assert idle.reason.startswith("joint shoulder_lift_joint at -1.571 rad")
    record = runtime.run_until_finished(runtime.submit(move(0.3)).id, 1.0)
    assert record.status is RunStatus.FAULTED and "joint_limit" in record.reason


def test_estop_works_when_idle_running_and_queued() -> None:
    runtime = Runtime("ur5")
    with pytest.raises(RuntimeStateError, match="not engaged"):
        runtime.reset_estop()
    runtime.estop("operator")  # idle
    steps(runtime, 2)
    assert runtime.estop_engaged
    with pytest.raises(RuntimeStateError, match="e-stop is engaged"):
        runtime.submit(move(0.3))
    runtime.reset_estop()
    running = runtime.submit(move(0.45)).id
    queued = runtime.submit(move(0.3)).id
    steps(runtime, 60)
    assert tool_speed(runtime, 5) > 0.02  # moving
    runtime.estop("light curtain")
    steps(runtime, 1)
    assert runtime.run(running).status is RunStatus.FAULTED
    assert runtime.run(running).reason == "estop: light curtain"
    assert runtime.run(queued).status is RunStatus.STOPPED
    assert "estop" in runtime.run(queued).reason
    steps(runtime, 60)
    assert tool_speed(runtime, 20) < 1e-3  # stands still
    runtime.reset_estop()
    again = runtime.run_until_finished(runtime.submit(move(0.3)).id, 10.0)
    assert again.status is RunStatus.SUCCEEDED, again.reason


@pytest.mark.parametrize(
    ("field", "kwargs"),
    [("force_limit", {"force_limit": -1.0}), ("watchdog_cycles", {"watchdog_cycles": 0}),
     ("joint_margin", {"joint_margin": math.nan})],
)  # fmt: skip
def test_bad_safety_settings_name_the_field(field: str, kwargs: dict[str, float]) -> None:
    with pytest.raises(ConfigurationError, match=f"safety.{field}"):
        SafetyConfig(**kwargs)  # type: ignore[arg-type]
