"""The configuration phase: a program checked completely and turned into a plan.

Every skill use is resolved through its prototype chain, every value checked against its
parameter (type, unit range, required), every ``$param`` reference and frame resolved, every
event given a target, every state reachable. Errors name the path of the offending field, e.g.
``program.root.children[1].values.force``. The plan is what the executor runs; the same
program always gives the same plan.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass, field
from typing import Any

from controlcore.errors import ProgramError
from controlcore.skills.document import ProgramDocument
from controlcore.skills.parameters import LINEAR_AXES, ROTATION_AXES, Axis, ParameterType
from controlcore.skills.prototypes import (
    ResolvedSkill,
    SkillLibrary,
    SkillRef,
    substitute,
)

OUTCOMES = ("succeeded", "failed")
DONE = "done"


@dataclass(frozen=True)
class MonitorPlan:
    path: str
    kind: str
    event: str
    fields: dict[str, Any]


@dataclass(frozen=True)
class NodePlan:
    path: str
    skill: str  # the skill's name
    kind: str
    values: dict[str, Any]
    priority: int = 0
    children: tuple[NodePlan, ...] = ()
    states: dict[str, NodePlan] = field(default_factory=dict)
    initial: str | None = None
    transitions: dict[tuple[str, str], str] = field(default_factory=dict)  # (state, event) -> to
    monitors: tuple[MonitorPlan, ...] = ()
    ends_on: frozenset[str] = frozenset()
    fails_on: frozenset[str] = frozenset()

    def events(self) -> set[str]:
        """Events this node can report to its parent."""
        own = {m.event for m in self.monitors}
        completes = (
            self.kind in ("move_to", "move_to_rotational", "sequence")
            or bool(self.ends_on)
            or (self.kind == "state_graph" and "succeeded" in self.transitions.values())
        )
        return own | ({DONE} if completes else set())


@dataclass(frozen=True)
class ProgramPlan:
    name: str
    root: NodePlan
    timeout: float


def plan_program(
    doc: ProgramDocument, library: SkillLibrary, frame_names: list[str]
) -> ProgramPlan:
    """Check ``doc`` completely against the library and the cell's frames."""
    skills = library.with_local(doc.skills)
    planner = _Planner(skills, frame_names)
    root = planner.node(doc.root, {}, "program.root")
    return ProgramPlan(doc.name, root, doc.timeout)


class _Planner:
    def __init__(self, library: SkillLibrary, frame_names: list[str]) -> None:
        self.library = library
        self.frames = frame_names
        self.depth = 0

    def node(self, ref: SkillRef, scope: dict[str, Any], path: str) -> NodePlan:
        self.depth += 1
        if self.depth > 32:
            raise ProgramError(path, "skills nest deeper than 32 levels (a recursive composite?)")
        try:
            skill = self.library.resolve(ref.skill, f"{path}.skill")
            values = self.values(skill, ref, scope, path)
            return self.structure(skill, ref, values, path)
        finally:
            self.depth -= 1

    def values(
        self, skill: ResolvedSkill, ref: SkillRef, scope: dict[str, Any], path: str
    ) -> dict[str, Any]:
        for name in ref.values:
            if name not in skill.parameters:
                known = ", ".join(sorted(skill.parameters)) or "none"
                raise ProgramError(
                    f"{path}.values.{name}",
                    f"skill {skill.name!r} has no parameter {name!r}; known: {known}",
                )
        merged = dict(skill.values)
        for name, raw in ref.values.items():
            merged[name] = substitute(raw, scope, f"{path}.values.{name}")
        checked: dict[str, Any] = {}
        for name, spec in skill.parameters.items():
            where = f"{path}.values.{name}"
            if name not in merged or merged[name] is None:
                raise ProgramError(
                    where,
                    f"required parameter of skill {skill.name!r} is missing"
                    + (f" [{spec.unit}]" if spec.unit else ""),
                )
            value = merged[name]
            checked[name] = value if isinstance(value, Axis) else spec.check(value, where)
            if spec.type is ParameterType.FRAME and checked[name] not in self.frames:
                raise ProgramError(
                    where, f"unknown frame {checked[name]!r}; known: {', '.join(self.frames)}"
                )
        return checked

    def structure(
        self, skill: ResolvedSkill, ref: SkillRef, values: dict[str, Any], path: str
    ) -> NodePlan:
        monitors = tuple(
            self.monitor(m.model_dump(), values, f"{path}.monitors[{i}]")
            for i, m in enumerate(skill.monitors)
        )
        common = dict(
            path=path,
            skill=skill.name,
            kind=skill.kind,
            values=values,
            priority=ref.priority,
            monitors=monitors,
            ends_on=frozenset(skill.ends_on),
            fails_on=frozenset(skill.fails_on),
        )
        if skill.elementary:
            node = NodePlan(**common)  # type: ignore[arg-type]
            self.check_events(node, path)
            return node
        if skill.kind in ("sequence", "concurrency"):
            if not skill.children:
                raise ProgramError(f"{path}.children", f"a {skill.kind} needs at least one child")
            children = tuple(
                self.node(c, values, f"{path}.children[{i}]") for i, c in enumerate(skill.children)
            )
            node = NodePlan(**common, children=children)  # type: ignore[arg-type]
            if skill.kind == "concurrency" and not node.ends_on:
                raise ProgramError(f"{path}.ends_on", "a concurrency needs an event that ends it")
            for i, child in enumerate(children):
                if skill.kind == "sequence" and DONE not in child.events():
                    raise ProgramError(
                        f"{path}.children[{i}]",
                        f"skill {child.skill!r} never completes, so the sequence "
                        "cannot go on; give it an event that ends it",
                    )
            self.check_events(node, path)
            return node
        return self.state_graph(skill, values, common, path)

    def state_graph(
        self, skill: ResolvedSkill, values: dict[str, Any], common: dict[str, Any], path: str
    ) -> NodePlan:
        if not skill.states:
            raise ProgramError(f"{path}.states", "a state graph needs at least one state")
        states = {
            name: self.node(ref, values, f"{path}.states.{name}")
            for name, ref in skill.states.items()
        }
        if skill.initial not in states:
            raise ProgramError(
                f"{path}.initial", f"{skill.initial!r} is not a state; known: {', '.join(states)}"
            )
        transitions: dict[tuple[str, str], str] = {}
        for i, t in enumerate(skill.transitions):
            where = f"{path}.transitions[{i}]"
            if t.source not in states:
                raise ProgramError(
                    f"{where}.source", f"{t.source!r} is not a state; known: {', '.join(states)}"
                )
            if t.target not in states and t.target not in OUTCOMES:
                raise ProgramError(
                    f"{where}.target",
                    f"{t.target!r} is neither a state nor one of {', '.join(OUTCOMES)}",
                )
            possible = states[t.source].events()
            if t.event not in possible:
                raise ProgramError(
                    f"{where}.event",
                    f"state {t.source!r} never fires {t.event!r}; it fires: "
                    f"{', '.join(sorted(possible)) or 'nothing'}",
                )
            transitions[(t.source, t.event)] = t.target
        reachable, todo = {skill.initial}, deque([skill.initial])
        while todo:
            state = todo.popleft()
            for (source, _), target in transitions.items():
                if source == state and target in states and target not in reachable:
                    reachable.add(target)
                    todo.append(target)
        unreachable = [s for s in states if s not in reachable]
        if unreachable:
            raise ProgramError(
                f"{path}.states.{unreachable[0]}",
                f"state {unreachable[0]!r} can never be reached from {skill.initial!r}",
            )
        for name in states:
            if not any(source == name for source, _ in transitions):
                raise ProgramError(
                    f"{path}.states.{name}", f"state {name!r} has no transition out of it"
                )
        node = NodePlan(**common, states=states, initial=skill.initial, transitions=transitions)
        return node

    def check_events(self, node: NodePlan, path: str) -> None:
        own = {m.event for m in node.monitors} | {DONE}
        for which, events in (("ends_on", node.ends_on), ("fails_on", node.fails_on)):
            for event in sorted(events):
                if event not in own:
                    raise ProgramError(
                        f"{path}.{which}", f"no monitor of skill {node.skill!r} fires {event!r}"
                    )

    def monitor(self, spec: dict[str, Any], scope: dict[str, Any], path: str) -> MonitorPlan:
        kind = spec["kind"]
        fields: dict[str, Any] = {}
        for key in ("axis", "frame", "threshold", "seconds", "constraint", "position", "rpy"):
            if spec.get(key) is not None:
                fields[key] = substitute(spec[key], scope, f"{path}.{key}")
        needs = {
            "force_threshold": ("axis", "threshold"),
            "torque_threshold": ("axis", "threshold"),
            "position_reached": ("position", "threshold"),
            "orientation_reached": ("rpy", "threshold"),
            "duration": ("seconds",),
            "control_error": ("constraint", "threshold"),
            "external": (),
            "fault": ("threshold",),
        }[kind]
        for key in needs:
            if key not in fields:
                raise ProgramError(f"{path}.{key}", f"a {kind} monitor needs {key!r}")
        for key in ("threshold", "seconds"):
            if key in fields and (
                isinstance(fields[key], bool) or not isinstance(fields[key], int | float)
            ):
                raise ProgramError(f"{path}.{key}", f"needs a number, got {fields[key]!r}")
        for key in ("position", "rpy"):
            if key in fields:
                value = fields[key]
                ok = (
                    isinstance(value, list | tuple)
                    and len(value) == 3
                    and all(isinstance(v, int | float) and not isinstance(v, bool) for v in value)
                )
                if not ok:
                    raise ProgramError(f"{path}.{key}", f"needs three numbers, got {value!r}")
                fields[key] = tuple(float(v) for v in value)
        if "axis" in fields:
            known = LINEAR_AXES if kind == "force_threshold" else ROTATION_AXES
            axis = fields["axis"]
            if not isinstance(axis, Axis):
                axis = Axis.parse(axis, known) if isinstance(axis, str) else None
            if axis is None or axis[0] not in known:
                raise ProgramError(
                    f"{path}.axis",
                    f"{fields['axis']!r} is not one of {', '.join(known)} (with an optional sign)",
                )
            fields["axis"] = axis
        frame = fields.get("frame")
        if frame is not None and frame not in self.frames:
            raise ProgramError(
                f"{path}.frame", f"unknown frame {frame!r}; known: {', '.join(self.frames)}"
            )
        return MonitorPlan(path, kind, spec["event"], fields)
