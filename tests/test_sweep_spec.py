"""Sweep specifications: the example file, the grid, overrides, errors naming the field."""

from __future__ import annotations

from pathlib import Path

import pytest

from controlcore.errors import SweepSpecError
from controlcore.sweep import SweepSpec, plan_cells
from tests.sweep_specs import short_press

ROOT = Path(__file__).resolve().parent.parent


def test_the_push_transfer_example_is_three_robots_five_plates_two_controllers() -> None:
    spec = SweepSpec.from_yaml(ROOT / "skill_library" / "sweeps" / "push_transfer.yaml")
    cells = plan_cells(spec)
    assert len(cells) == spec.cell_count == 30
    assert {c.key.robot for c in cells} == {"ur5", "panda", "xarm7"}
    assert sorted({c.key.stiffness for c in cells}) == [260.0, 10800.0, 18200.0, 25584.0, 54600.0]
    assert [c.index for c in cells] == list(range(30))
    controllers = {c.key.variant: _push_values(c.program)["controller"] for c in cells}
    assert controllers == {"ppc": "ppc", "impedance": "impedance"}


def _push_values(program: object) -> dict[str, object]:
    from controlcore.skills.document import ProgramDocument

    assert isinstance(program, ProgramDocument)
    press = next(p for p in program.skills if p.name == "press_and_hold")
    assert press.children is not None
    return next(c.values for c in press.children if c.skill == "push")


def test_overrides_merge_into_every_use_and_keep_the_programs_own_values() -> None:
    spec = short_press(grid={"variants": {"soft": {"push": {"controller": "impedance"}}}})
    values = _push_values(spec.program_for("soft"))
    assert values == {"axis": "-z", "force": "$force", "controller": "impedance"}
    press = next(p for p in spec.program_for("soft").skills if p.name == "press_on_plate")
    assert press.children is not None
    assert press.children[2].values == {"force": 10.0, "seconds": 0.5}  # the sweep-wide one


def test_repetitions_run_with_consecutive_seeds() -> None:
    cells = plan_cells(short_press(repetitions=3, seed=7))
    assert [(c.key.repetition, c.seed) for c in cells] == [(0, 7), (1, 8), (2, 9)]


@pytest.mark.parametrize(
    ("changes", "field", "words"),
    [
        ({"grid": {"robots": ["ur5", "ur10"]}}, "grid.robots.1", "known: panda, ur5, xarm7"),
        ({"grid": {"stiffness": [260.0, -5.0]}}, "grid.stiffness.1", "greater than 0"),
        ({"grid": {"latency_cycles": [0, 0]}}, "grid.latency_cycles", "repeat"),
        ({"grid": {"noise_force": ["loud"]}}, "grid.noise_force.0", "number"),
        ({"repetitions": 0}, "repetitions", "greater than or equal to 1"),
        ({"max_time": 0.0}, "max_time", "greater than 0"),
        ({"program": {"name": "press_on_plates"}}, "program.name", "known: "),
        ({"program": {"name": "approach_plate"}}, "program.name", "not a skill program"),
        ({"program": {}}, "program", "exactly one of name and document"),
        ({"program": {"name": "press_on_plate", "overrides": {"pushh": {"force": 1.0}}}},
         "program.overrides.pushh", "uses no skill 'pushh'"),
        ({"grid": {"variants": {"slow": {"push": {"controller": "pid"}}}}},
         "grid.variants.slow", "controller: 'pid' is not one of proportional, ppc, impedance"),
        ({"grid": {"variants": {"slow": {"press_and_hold": {"force": 500.0}}}}},
         "grid.variants.slow", "above the maximum 100"),
    ],
)  # fmt: skip
def test_an_invalid_spec_names_the_field(
    changes: dict[str, object], field: str, words: str
) -> None:
    with pytest.raises(SweepSpecError) as caught:
        short_press(**changes)
    assert caught.value.field == field
    assert words in caught.value.reason


def test_yaml_that_is_no_mapping_is_refused() -> None:
    with pytest.raises(SweepSpecError, match="spec: needs a mapping"):
        SweepSpec.from_yaml("- a list")
