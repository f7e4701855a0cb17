"""Programs are checked completely before anything moves; errors name the field's path."""

from __future__ import annotations

from typing import Any

import pytest

from controlcore.errors import ProgramError
from controlcore.itasc import FrameRegistry
from controlcore.sim.scene import CellSpec, cell_frames
from controlcore.skills.document import ProgramDocument
from controlcore.skills.plan import plan_program
from controlcore.skills.prototypes import SkillLibrary

LIBRARY = SkillLibrary.load()
FRAMES = FrameRegistry(cell_frames(CellSpec())).names()


def plan(doc: dict[str, Any]) -> None:
    plan_program(ProgramDocument.model_validate({"name": "test", **doc}), LIBRARY, FRAMES)


def contact(**values: Any) -> dict[str, Any]:
    return {"root": {"skill": "move_into_contact", "values": values}}


SLIDE = {"skill": "slide_into_contact", "values": {"direction": "x", "press_axis": "-z"}}
BAD_VALUES = [
    (contact(), "program.root.values.direction", "required parameter .* missing"),
    (contact(direction="-w"), "program.root.values.direction", "not an axis"),
    (contact(direction="-z", speed=5.0), "program.root.values.speed", "above the maximum"),
    (contact(direction="-z", sped=0.1), "program.root.values.sped",
     "no parameter 'sped'; known: .*speed"),
    (contact(direction="-z", frame="tabel"), "program.root.values.frame",
     "unknown frame 'tabel'; known: world, plate, din_rail, door_lock, entry"),
    ({"root": SLIDE}, "program.root.values.press_force", "required parameter"),
    ({"root": {"skill": "wiggle"}}, "program.root.skill", "unknown skill 'wiggle'"),
]  # fmt: skip


@pytest.mark.parametrize(("doc", "path", "reason"), BAD_VALUES)
def test_invalid_values_are_named(doc: dict[str, Any], path: str, reason: str) -> None:
    with pytest.raises(ProgramError, match=reason) as info:
        plan(doc)
    assert info.value.field == path


def local(skill: dict[str, Any], values: dict[str, Any] | None = None) -> dict[str, Any]:
    return {"skills": [skill], "root": {"skill": skill["name"], "values": values or {}}}


def test_a_reference_to_a_missing_parameter_is_named() -> None:
    skill = {"name": "mine", "kind": "concurrency", "ends_on": ["held"],
             "children": [{"skill": "push", "values": {"axis": "-z", "force": "$forse"}}],
             "monitors": [{"kind": "duration", "event": "held", "seconds": 1.0}]}  # fmt: skip
    with pytest.raises(ProgramError, match=r"\$forse refers to no parameter") as info:
        plan(local(skill))
    assert info.value.field == "program.root.children[0].values.force"


def test_a_concurrency_must_end_and_a_sequence_child_must_complete() -> None:
    endless = {"name": "endless", "kind": "concurrency", "children": [{"skill": "hold_pose"}]}
    with pytest.raises(ProgramError, match="needs an event that ends it") as info:
        plan(local(endless))
    assert info.value.field == "program.root.ends_on"
    stuck = {"name": "stuck", "kind": "sequence", "children": [{"skill": "hold_pose"}]}
    with pytest.raises(ProgramError, match="never completes") as info:
        plan(local(stuck))
    assert info.value.field == "program.root.children[0]"


def graph(**changes: Any) -> dict[str, Any]:
    skill = {
        "name": "g", "kind": "state_graph", "initial": "approach",
        "states": {
            "approach": {"skill": "move_into_contact", "values": {"direction": "-z"}},
            "retract": {"skill": "move_to", "values": {"position": [0.4, 0.0, 0.3]}},
            "orphan": {"skill": "move_to", "values": {"position": [0.4, 0.1, 0.3]}},
        },
        "transitions": [
            {"source": "approach", "event": "done", "target": "retract"},
            {"source": "retract", "event": "done", "target": "succeeded"},
            {"source": "orphan", "event": "done", "target": "succeeded"},
        ],
    }  # fmt: skip
    skill.update(changes)
    return local(skill)


def test_unreachable_states_and_impossible_events_are_refused() -> None:
    with pytest.raises(ProgramError, match="'orphan' can never be reached") as info:
        plan(graph())
    assert info.value.field == "program.root.states.orphan"
    bad_event = graph(
        states={"approach": {"skill": "move_into_contact", "values": {"direction": "-z"}}},
        transitions=[{"source": "approach", "event": "contakt", "target": "succeeded"}],
    )
    with pytest.raises(ProgramError, match=r"never fires 'contakt'; it fires: .*contact") as info:
        plan(bad_event)
    assert info.value.field == "program.root.transitions[0].event"
    bad_target = graph(
        states={"approach": {"skill": "move_into_contact", "values": {"direction": "-z"}}},
        transitions=[{"source": "approach", "event": "done", "target": "retrakt"}],
    )
    with pytest.raises(ProgramError, match="neither a state nor one of succeeded, failed"):
        plan(bad_target)


def test_the_example_programs_are_valid() -> None:
    import yaml

    from controlcore.skills.prototypes import LIBRARY_DIR

    for path in sorted((LIBRARY_DIR.parent / "programs").glob("*.yaml")):
        data = yaml.safe_load(path.read_text())
        if data.get("kind") == "program":
            plan_program(ProgramDocument.model_validate(data), LIBRARY, FRAMES)


def wrap(children: list[dict[str, Any]], **extra: Any) -> dict[str, Any]:
    """A program-local concurrency around ``children`` that ends after a while."""
    skill = {"name": "c", "kind": "concurrency", "children": children,
             "monitors": [{"kind": "duration", "event": "t", "seconds": 1.0}], "ends_on": ["t"],
             **extra}  # fmt: skip
    return local(skill)


REFUSED = [
    # an axis passed down is checked again against the parameter it lands in
    (local({"name": "m", "kind": "concurrency", "ends_on": ["t"],
            "parameters": {"d": {"type": "axis", "visibility": "required"}},
            "children": [{"skill": "move", "values": {"axis": "x", "speed": "$d"}}],
            "monitors": [{"kind": "duration", "event": "t", "seconds": 1.0}]}, {"d": "-z"}),
     "program.root.children[0].values.speed", "needs a number"),
    (wrap([{"skill": "push", "values": {"axis": "ry", "force": 1.0}}]),
     "program.root.children[0].values.axis", "not an axis"),
    # an elementary kind needs its parameters
    ({"skills": [{"name": "bad_push", "kind": "push",
                  "parameters": {"axis": {"type": "axis"}, "force": {"type": "text"}}}],
      "root": {"skill": "bad_push", "values": {"axis": "z", "force": "hard"}}},
     "program.root.skill", "needs a parameter 'force' of type number"),
    (wrap([{"skill": "hold_pose"}], monitors=[{"kind": "control_error", "event": "ok",
                                               "constraint": "push", "threshold": 0.1}],
          ends_on=["ok"]),
     "program.root.monitors[0].constraint", "exactly one elementary child; children: hold_pose"),
    (wrap([{"skill": "hold_pose"}], ends_on=["done"]), "program.root.ends_on",
     "what a skill reports"),
    (wrap([{"skill": "hold_pose"}], monitors=[{"kind": "fault", "event": "f",
                                               "threshold": float("nan")}], ends_on=["f"]),
     "program.root.monitors[0].threshold", "finite"),
    ({"skills": [{"name": "push", "prototype": "move"}], "root": {"skill": "push"}},
     "program.skills[0].name", "is a library skill"),
    (local({"name": "s", "kind": "sequence",
            "children": [{"skill": "move_to", "priority": 2,
                          "values": {"position": [0.4, 0, 0.3]}}]}),
     "program.root.children[0].priority", "a sequence runs one child at a time"),
]  # fmt: skip


@pytest.mark.parametrize(("doc", "path", "reason"), REFUSED)
def test_programs_that_would_misbehave_are_refused(
    doc: dict[str, Any], path: str, reason: str
) -> None:
    with pytest.raises(ProgramError, match=reason) as info:
        plan(doc)
    assert info.value.field == path


def test_state_graph_names_and_duplicate_transitions_are_refused() -> None:
    lift = {"skill": "move_to", "values": {"position": [0.4, 0.0, 0.3]}}
    named_outcome = graph(
        states={"succeeded": lift}, initial="succeeded",
        transitions=[{"source": "succeeded", "event": "done", "target": "failed"}],
    )  # fmt: skip
    with pytest.raises(ProgramError, match="is an outcome, not a state name"):
        plan(named_outcome)
    twice = graph(
        states={"approach": {"skill": "move_into_contact", "values": {"direction": "-z"}}},
        transitions=[{"source": "approach", "event": "contact", "target": "succeeded"},
                     {"source": "approach", "event": "contact", "target": "failed"}],
    )  # fmt: skip
    with pytest.raises(ProgramError, match="already has a transition on 'contact'") as info:
        plan(twice)
    assert info.value.field == "program.root.transitions[1]"


def test_a_program_that_expands_too_far_is_refused() -> None:
    skills = [
        {
            "name": "s0",
            "kind": "sequence",
            "children": [{"skill": "move_to", "values": {"position": [0.4, 0.0, 0.3]}}],
        }
    ]
    for i in range(1, 14):  # every level doubles the skill uses
        skills.append({"name": f"s{i}", "kind": "sequence",
                       "children": [{"skill": f"s{i - 1}"}, {"skill": f"s{i - 1}"}]})  # fmt: skip
    with pytest.raises(ProgramError, match="more than 2000 skill uses"):
        plan({"skills": skills, "root": {"skill": "s13"}})
