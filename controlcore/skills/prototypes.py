"""Skill prototypes and the library that resolves them.

Skills are defined prototype-based: a skill is another skill with some parameter values
overridden (``prototype`` names the skill it clones), and there is no split between classes
and instances. The chain ends at a skill that declares its ``kind``: one of the elementary
kinds (move, push, hold pose ...) or a composite (sequence, concurrency, state graph).
Composites name their children by skill name and pass values, literally or as ``$param``
references to their own parameters.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any, Literal, get_args

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError

from controlcore.errors import ConfigurationError, ProgramError, UnknownNameError
from controlcore.skills.parameters import ParameterSpec

ElementaryKind = Literal[
    "move", "move_rotational", "move_to", "move_to_rotational", "push", "push_rotational",
    "hold_pose", "excite", "synthesize",
]  # fmt: skip
CompositeKind = Literal["sequence", "concurrency", "state_graph"]
Kind = ElementaryKind | CompositeKind
ELEMENTARY_KINDS: tuple[str, ...] = get_args(ElementaryKind)
COMPOSITE_KINDS: tuple[str, ...] = get_args(CompositeKind)


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class SkillRef(_Model):
    """A use of a skill inside a composite or as a program's root."""

    skill: str = Field(description="name of the skill prototype")
    priority: int = Field(0, ge=0, le=100, description="inside a concurrency: 0 is the highest")
    values: dict[str, Any] = Field(default_factory=dict, description="parameter values")


class MonitorSpec(_Model):
    """A condition on a signal that fires ``event``. Fields hold values or ``$param``."""

    kind: Literal[
        "force_threshold", "torque_threshold", "position_reached", "orientation_reached",
        "duration", "control_error", "model_error_below", "external", "fault",
    ]  # fmt: skip
    event: str = Field(min_length=1)
    axis: str | None = Field(None, description="force/torque: signed axis of the frame")
    frame: str | None = Field(None, description="force/torque: object frame (default world)")
    threshold: Any = Field(
        None, description="[N], [N m], control error, maximum force, or tolerance [m], [rad]"
    )
    position: Any = Field(None, description="position_reached: [x, y, z] in the frame [m]")
    rpy: Any = Field(None, description="orientation_reached: roll, pitch, yaw in the frame")
    seconds: Any = Field(None, description="duration [s]")
    constraint: str | None = Field(None, description="control_error: the child skill's name")
    model: str | None = Field(
        None, description="model_error_below: name of the identified model (m/s or rad/s)"
    )


class Transition(_Model):
    source: str = Field(description="state the transition leaves")
    event: str = Field(description="event that triggers it ('done' when the state completes)")
    target: str = Field(description="next state, or 'succeeded' / 'failed'")


class SkillPrototype(_Model):
    name: str = Field(min_length=1, max_length=100, pattern=r"^[a-z][a-z0-9_]*$")
    prototype: str | None = Field(None, description="the skill this one clones")
    kind: Kind | None = Field(None, description="only where a chain starts")
    description: str = ""
    parameters: dict[str, ParameterSpec] = Field(default_factory=dict)
    values: dict[str, Any] = Field(default_factory=dict, description="parameter overrides")
    children: list[SkillRef] | None = Field(None, description="sequence, concurrency")
    states: dict[str, SkillRef] | None = Field(None, description="state graph")
    initial: str | None = None
    transitions: list[Transition] | None = None
    monitors: list[MonitorSpec] | None = None
    ends_on: list[str] | None = Field(None, description="events that complete the skill")
    fails_on: list[str] | None = Field(None, description="events that fail the skill")


class ResolvedSkill(_Model):
    """A prototype chain flattened: kind, all parameters, merged values, structure."""

    name: str
    chain: tuple[str, ...]
    kind: Kind
    description: str
    parameters: dict[str, ParameterSpec]
    values: dict[str, Any]
    children: list[SkillRef]
    states: dict[str, SkillRef]
    initial: str | None
    transitions: list[Transition]
    monitors: list[MonitorSpec]
    ends_on: list[str]
    fails_on: list[str]

    @property
    def elementary(self) -> bool:
        return self.kind in ELEMENTARY_KINDS


LIBRARY_DIR = Path(__file__).resolve().parents[2] / "skill_library" / "skills"
PROGRAMS_DIR = LIBRARY_DIR.parent / "programs"  # the built-in program documents


class SkillLibrary:
    """The library's prototypes plus user and program-local ones; resolves chains."""

    def __init__(self, prototypes: Iterable[SkillPrototype] = ()) -> None:
        self._skills: dict[str, SkillPrototype] = {}
        for p in prototypes:
            self.add(p)

    @staticmethod
    def load(directory: Path = LIBRARY_DIR) -> SkillLibrary:
        library = SkillLibrary()
        for path in sorted(directory.glob("*.yaml")):
            try:
                documents = list(yaml.safe_load_all(path.read_text()))
                for data in documents:
                    library.add(SkillPrototype.model_validate(data))
            except (yaml.YAMLError, ValidationError) as exc:
                raise ConfigurationError(f"skill library file {path.name}: {exc}") from exc
        return library

    def add(self, prototype: SkillPrototype) -> None:
        if prototype.name in self._skills:
            raise ConfigurationError(f"skill {prototype.name!r} is defined twice")
        self._skills[prototype.name] = prototype

    def with_local(self, prototypes: Iterable[SkillPrototype]) -> SkillLibrary:
        """A copy that also knows ``prototypes`` (a program's own skills)."""
        copy = SkillLibrary(self._skills.values())
        for p in prototypes:
            copy.add(p)
        return copy

    def names(self) -> list[str]:
        return sorted(self._skills)

    def get(self, name: str) -> SkillPrototype:
        try:
            return self._skills[name]
        except KeyError:
            raise UnknownNameError("skill", name, self.names()) from None

    def resolve(self, name: str, path: str = "skill") -> ResolvedSkill:
        """Flatten the prototype chain of ``name``; ProgramError (at ``path``) on an unknown
        prototype or a cycle."""
        chain: list[SkillPrototype] = []
        current: str | None = name
        while current is not None:
            if current not in self._skills:
                raise ProgramError(path, str(UnknownNameError("skill", current, self.names())))
            if any(p.name == current for p in chain):
                cycle = " -> ".join([*(p.name for p in chain), current])
                raise ProgramError(path, f"prototype cycle {cycle}")
            proto = self._skills[current]
            chain.append(proto)
            current = proto.prototype
        root = chain[-1]
        if root.kind is None:
            raise ProgramError(path, f"skill {root.name!r} has neither a prototype nor a kind")
        for p in chain[:-1]:
            if p.kind is not None and p.kind != root.kind:
                raise ProgramError(path, f"skill {p.name!r} cannot change the kind {root.kind!r}")
        parameters: dict[str, ParameterSpec] = {}
        values: dict[str, Any] = {}
        for p in reversed(chain):  # root first, so clones override
            parameters.update(p.parameters)
            values.update({k: v.default for k, v in p.parameters.items() if v.default is not None})
            values.update(p.values)
        nearest = _nearest(chain)
        return ResolvedSkill(
            name=name,
            chain=tuple(p.name for p in chain),
            kind=root.kind,
            description=next((p.description for p in chain if p.description), ""),
            parameters=parameters,
            values=values,
            children=nearest("children", []),
            states=nearest("states", {}),
            initial=nearest("initial", None),
            transitions=nearest("transitions", []),
            monitors=nearest("monitors", []),
            ends_on=nearest("ends_on", []),
            fails_on=nearest("fails_on", []),
        )


def _nearest(chain: list[SkillPrototype]) -> Any:
    def get(field: str, default: Any) -> Any:
        for p in chain:  # the clone first
            value = getattr(p, field)
            if value is not None:
                return value
        return default

    return get


def substitute(value: Any, scope: Mapping[str, Any], path: str) -> Any:
    """Replace a ``$name`` reference by the value of the enclosing skill's parameter."""
    if isinstance(value, str) and value.startswith("$"):
        name = value[1:]
        if name not in scope:
            raise ProgramError(
                path,
                f"{value} refers to no parameter of the enclosing skill; "
                f"known: {', '.join(sorted(scope)) or 'none'}",
            )
        return scope[name]
    return value
