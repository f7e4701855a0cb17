"""Programs run in the simulated cell: composites end on their own monitors, from real
contact forces; the same program file runs on every robot."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pytest
import yaml

from controlcore.runtime import RunStatus, Runtime
from controlcore.skills.document import ProgramDocument
from tests.conftest import ROBOTS

PROGRAMS = Path(__file__).resolve().parent.parent / "skill_library" / "programs"


def load(name: str) -> ProgramDocument:
    return ProgramDocument.model_validate(yaml.safe_load((PROGRAMS / name).read_text()))


@pytest.mark.parametrize("robot", ROBOTS)
def test_press_on_plate_runs_on_every_robot_from_one_file(robot: str) -> None:
    runtime = Runtime(robot)
    record = runtime.run_until_finished(runtime.submit(load("press_on_plate.yaml")).id, 60.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    events = [(e["path"], e["event"]) for e in record.events]
    assert events == [
        ("program.root.children[0]", "done"),
        ("program.root.children[1]", "contact"),
        ("program.root.children[1]", "done"),
        ("program.root.children[2]", "held"),
        ("program.root.children[2]", "done"),
        ("program.root", "done"),
    ]
    rows, _ = runtime.telemetry.since(0)
    contact_t = next(e["t"] for e in record.events if e["event"] == "contact")
    at_contact = rows[np.searchsorted(rows["t"], contact_t + record.started_at)]
    assert at_contact["plate_deflection"] > 1e-5  # the event came from touching the plate
    stiffness = runtime.cell_spec.plate.stiffness
    pressed = rows["plate_deflection"][-50:].mean() * stiffness  # [N] at the end
    assert 8.0 < pressed < 11.0  # pushing 10 N, the spring says so


def test_approach_moves_only_along_its_axis() -> None:
    runtime = Runtime("ur5")
    doc = ProgramDocument.model_validate(
        {"name": "approach", "root": {"skill": "move_into_contact",
                                       "values": {"direction": "-z", "contact_force": 2.0}}}
    )  # fmt: skip
    start = runtime.kinematics.forward(np.asarray(runtime.profile.home), "tcp")
    record = runtime.run_until_finished(runtime.submit(doc).id, 30.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    rows, _ = runtime.telemetry.since(0)
    drift = rows["tcp_position"][:, :2] - start.translation[:2]
    assert np.abs(drift).max() < 5e-4  # hold pose keeps x, y while moving along -z
    assert rows["tcp_position"][-1, 2] < start.translation[2] - 0.1


def graph(extra: dict[str, Any] | None = None) -> ProgramDocument:
    wait = {"name": "wait_for_go", "kind": "concurrency", "children": [{"skill": "hold_pose"}],
            "monitors": [{"kind": "external", "event": "go"},
                         {"kind": "duration", "event": "too_long", "seconds": 5.0}],
            "ends_on": ["go"], "fails_on": ["too_long"]}  # fmt: skip
    cell = {
        "name": "cell", "kind": "state_graph", "initial": "wait",
        "states": {"wait": {"skill": "wait_for_go"},
                   "lift": {"skill": "move_to", "values": {"position": [0.45, 0.1, 0.3]}}},
        "transitions": [{"source": "wait", "event": "go", "target": "lift"},
                        {"source": "wait", "event": "done", "target": "lift"},
                        {"source": "lift", "event": "done", "target": "succeeded"}],
    }  # fmt: skip
    return ProgramDocument.model_validate(
        {"name": "graph", "skills": [wait, cell], "root": {"skill": "cell"}, **(extra or {})}
    )


def test_a_state_graph_follows_an_external_event() -> None:
    runtime = Runtime("xarm7")
    run_id = runtime.submit(graph()).id
    for _ in range(100):  # 0.4 s waiting
        runtime.step()
    assert runtime.run(run_id).status is RunStatus.RUNNING
    runtime.signal("go")
    record = runtime.run_until_finished(run_id, 20.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    go = next(e for e in record.events if e["event"] == "go")
    assert 0.35 < go["t"] < 0.5
    assert [e["event"] for e in record.events][-2:] == ["done", "done"]


def test_a_fails_on_event_fails_the_run_with_its_name() -> None:
    runtime = Runtime("ur5")
    record = runtime.run_until_finished(runtime.submit(graph()).id, 20.0)  # nobody says go
    assert record.status is RunStatus.FAILED
    assert "too_long" in record.reason and "program.root.states.wait" in record.reason


ASSEMBLIES = [
    ("din_rail_clip.yaml", "din_rail", "snapped", 0),  # slides along world x
    ("door_handle_insert.yaml", "door_lock", "stopped", 1),  # slides along world y
]


@pytest.mark.parametrize("robot", ROBOTS)
@pytest.mark.parametrize(("program", "fixture", "final", "axis"), ASSEMBLIES)
def test_assembly_programs_run_on_every_robot_from_one_file(
    robot: str, program: str, fixture: str, final: str, axis: int
) -> None:
    runtime = Runtime(robot)
    record = runtime.run_until_finished(runtime.submit(load(program)).id, 60.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    assert [e["event"] for e in record.events] == [
        "done", "contact", "done", "contact", "done", final, "done", "done"
    ]  # fmt: skip
    # the events came from contact: the tip stopped at the end stop, and the final torque
    # turned the fixture's latch against its spring
    spec = runtime.cell_spec.fixtures()[fixture]
    rows, _ = runtime.telemetry.since(0)
    slide_end = [e["t"] for e in record.events if e["event"] == "contact"][1]
    row = rows[np.searchsorted(rows["t"], slide_end + record.started_at)]
    stop_face = spec.frame().act(np.array([spec.width / 2 - spec.stop_width, 0.0, 0.0]))
    half = np.asarray(runtime.profile.tool.tip)
    front = row["tcp_position"][axis] + np.abs(row["tcp_rotation"][axis, :2]) @ half[:2]
    assert abs(stop_face[axis] - front) < 0.002  # [m] the tip's front is at the stop face
    latch = runtime.cell.model.joint(f"{fixture}_latch")
    angle = float(runtime.cell.data.qpos[latch.qposadr[0]])
    assert abs(angle) > 0.05  # [rad] the latch spring gives the torque that ends the program


def test_a_position_reached_monitor_ends_a_move() -> None:
    runtime = Runtime("panda")
    start = runtime.kinematics.forward(np.asarray(runtime.profile.home), "tcp").translation
    goal = [float(start[0]), float(start[1]), float(start[2]) - 0.05]
    slide = {"name": "lower_5cm", "kind": "concurrency",
             "children": [{"skill": "move", "values": {"axis": "-z", "speed": 0.05}},
                          {"skill": "hold_pose", "priority": 1}],
             "monitors": [{"kind": "position_reached", "event": "there", "position": goal,
                           "threshold": 0.002}],
             "ends_on": ["there"]}  # fmt: skip
    doc = ProgramDocument.model_validate({"name": "lower", "skills": [slide],
                                          "root": {"skill": "lower_5cm"}})  # fmt: skip
    record = runtime.run_until_finished(runtime.submit(doc).id, 10.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    assert [e["event"] for e in record.events] == ["there", "done"]
    assert abs(record.events[0]["t"] - (0.05 - 0.002) / 0.05) < 0.15  # [s] 5 cm at 5 cm/s


def run(doc: dict[str, Any], robot: str = "ur5", max_time: float = 30.0,
        signals: tuple[tuple[int, str], ...] = ()) -> Any:  # fmt: skip
    runtime = Runtime(robot)
    run_id = runtime.submit(ProgramDocument.model_validate({"name": "t", **doc})).id
    for ticks, event in signals:
        for _ in range(ticks):
            runtime.step()
        runtime.signal(event)
    return runtime.run_until_finished(run_id, max_time)


def test_a_finished_sequence_inside_a_concurrency_stays_quiet() -> None:
    reach = {
        "name": "reach",
        "kind": "sequence",
        "children": [{"skill": "move_to", "values": {"position": [0.45, 0.1, 0.3]}}],
    }
    both = {
        "name": "both",
        "kind": "concurrency",
        "children": [{"skill": "reach"}, {"skill": "hold_pose", "priority": 1}],
        "monitors": [{"kind": "duration", "event": "t", "seconds": 4.0}],
        "ends_on": ["t"],
    }
    record = run({"skills": [reach, both], "root": {"skill": "both"}})  # fmt: skip
    assert record.status is RunStatus.SUCCEEDED, record.reason
    events = [(e["path"].removeprefix("program.root"), e["event"]) for e in record.events]
    assert events == [(".children[0].children[0]", "done"), (".children[0]", "done"),
                      ("", "t"), ("", "done")]  # fmt: skip


def test_a_control_error_monitor_watches_its_child() -> None:
    near = {"name": "near", "kind": "concurrency",
            "children": [{"skill": "move_to", "values": {"position": [0.45, 0.1, 0.3]}},
                         {"skill": "hold_pose", "priority": 1}],
            "monitors": [{"kind": "control_error", "event": "close", "constraint": "move_to",
                          "threshold": 0.05}], "ends_on": ["close"]}  # fmt: skip
    record = run({"skills": [near], "root": {"skill": "near"}})
    assert record.status is RunStatus.SUCCEEDED, record.reason
    assert record.events[0]["event"] == "close"  # before move_to is done (at 1 mm)


def test_an_external_event_counts_only_for_skills_entered_before_it() -> None:
    wait = {
        "name": "wait_go",
        "kind": "concurrency",
        "children": [{"skill": "hold_pose"}],
        "monitors": [
            {"kind": "external", "event": "go"},
            {"kind": "duration", "event": "too_long", "seconds": 2.0},
        ],
        "ends_on": ["go"],
        "fails_on": ["too_long"],
    }
    twice = {"name": "twice", "kind": "sequence",
             "children": [{"skill": "wait_go"},
                          {"skill": "move_to", "values": {"position": [0.45, 0.1, 0.3]}},
                          {"skill": "wait_go"}]}  # fmt: skip
    record = run({"skills": [wait, twice], "root": {"skill": "twice"}}, signals=((50, "go"),))
    assert record.status is RunStatus.FAILED  # the second wait needs a go of its own
    assert "program.root.children[2]: event 'too_long'" in record.reason


def test_a_monitor_in_the_entry_frame_measures_from_the_entry_pose() -> None:
    lower = {"name": "lower", "kind": "concurrency",
             "children": [{"skill": "move", "values": {"axis": "-z", "speed": 0.05}},
                          {"skill": "hold_pose", "priority": 1}],
             "monitors": [{"kind": "position_reached", "event": "down", "frame": "entry",
                           "position": [0.0, 0.0, 0.02], "threshold": 0.002}],
             "ends_on": ["down"]}  # fmt: skip
    # the entry frame is the tool's pose at entry: its z axis points down, along the motion
    record = run({"skills": [lower], "root": {"skill": "lower"}}, robot="panda")
    assert record.status is RunStatus.SUCCEEDED, record.reason
    assert 0.25 < record.events[0]["t"] < 0.55  # 18-22 mm at 50 mm/s, plus the servo lag


def test_priority_paths_of_different_depth_share_levels() -> None:
    from controlcore.skills.executor import _ranks

    ranks = _ranks({(0,), (0, 0), (0, 1), (1,)})
    assert ranks[(0,)] == ranks[(0, 0)] == 0  # declared 0 inside a 0: the same level
    assert ranks[(0, 1)] == 1 and ranks[(1,)] == 2


def test_the_excitation_program_steps_back_and_forth_repeatably() -> None:
    from controlcore.skills.excitation import StepSchedule

    a, b = StepSchedule(0.05, 0.2, 0.8, seed=3), StepSchedule(0.05, 0.2, 0.8, seed=3)
    times = np.arange(0.0, 20.0, 0.004)
    va = np.array([a(t) for t in times])
    np.testing.assert_array_equal(va, [b(t) for t in times])  # the same seed, the same steps
    assert np.abs(va).max() <= 0.05 and np.abs(va).min() >= 0.05 / 3
    changes = np.flatnonzero(np.diff(np.sign(va)))
    assert len(changes) > 20  # back and forth
    # steps come in pairs there and back: the commanded displacement returns to zero
    displacement = np.cumsum(va) * 0.004
    assert np.abs(displacement).max() < 0.05 * 0.8 + 1e-9
    runtime = Runtime("ur5", telemetry_capacity=1 << 14)
    doc = load("excite_z.yaml")
    record = runtime.run_until_finished(runtime.submit(doc).id, 90.0)
    assert record.status is RunStatus.SUCCEEDED, record.reason
    rows, _ = runtime.telemetry.since(0)
    z = rows["tcp_position"][:, 2]
    moving = rows[-int(50.0 * 125) :]  # the last 50 s: inside the excitation
    assert np.ptp(moving["tcp_position"][:, 2]) > 0.01  # it moves along z ...
    assert np.ptp(moving["tcp_position"][:, 0]) < 0.002  # ... and holds x
    assert abs(z[-1] - 0.25) < 0.04  # and stays near where it started
