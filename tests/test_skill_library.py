"""The skill library as data: prototype resolution, overrides, errors that list what exists."""

from __future__ import annotations

import pytest

from controlcore.errors import ConfigurationError, ProgramError
from controlcore.skills.parameters import Visibility
from controlcore.skills.prototypes import (
    COMPOSITE_KINDS,
    ELEMENTARY_KINDS,
    SkillLibrary,
    SkillPrototype,
)

LIBRARY = SkillLibrary.load()


def test_the_library_has_the_elementary_and_composite_skills_of_the_spec() -> None:
    names = set(LIBRARY.names())
    assert set(ELEMENTARY_KINDS) <= names
    assert {"move_into_contact", "slide_into_contact", "rotational_snap",
            "pivot_into_contact"} <= names  # fmt: skip
    for name in LIBRARY.names():
        resolved = LIBRARY.resolve(name)
        assert resolved.kind in (*ELEMENTARY_KINDS, *COMPOSITE_KINDS)
        for parameter in resolved.parameters.values():  # every number carries its unit
            if parameter.type == "number":
                assert parameter.unit, f"{name}: parameter without unit"


def test_a_clone_overrides_values_and_inherits_the_rest() -> None:
    library = LIBRARY.with_local(
        [
            SkillPrototype(name="gentle_contact", prototype="move_into_contact",
                           values={"speed": 0.005}),
            SkillPrototype(name="gentle_contact_z", prototype="gentle_contact",
                           values={"direction": "-z"}),
        ]
    )  # fmt: skip
    resolved = library.resolve("gentle_contact_z")
    assert resolved.chain == ("gentle_contact_z", "gentle_contact", "move_into_contact")
    assert resolved.kind == "concurrency"
    assert resolved.values["speed"] == 0.005  # from the middle of the chain
    assert resolved.values["direction"] == "-z"  # from the clone
    assert resolved.values["contact_force"] == 3.0  # the library default
    assert [c.skill for c in resolved.children] == ["move", "hold_pose"]
    assert resolved.parameters["direction"].visibility is Visibility.REQUIRED


def test_an_unknown_prototype_lists_the_known_ones() -> None:
    library = LIBRARY.with_local([SkillPrototype(name="mine", prototype="mov_into_contact")])
    with pytest.raises(
        ProgramError, match=r"unknown skill 'mov_into_contact'; known: .*move_into_contact"
    ):
        library.resolve("mine", "program.root.skill")


def test_prototype_cycles_and_duplicates_are_refused() -> None:
    looped = LIBRARY.with_local(
        [SkillPrototype(name="a", prototype="b"), SkillPrototype(name="b", prototype="a")]
    )
    with pytest.raises(ProgramError, match="prototype cycle a -> b -> a"):
        looped.resolve("a")
    with pytest.raises(ConfigurationError, match="defined twice"):
        LIBRARY.with_local([SkillPrototype(name="push", prototype="move")])
