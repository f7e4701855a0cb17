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
from controlcore.skills.parameters import Axis, ParameterSpec, ParameterType
from controlcore.skills.prototypes import (
    ResolvedSkill,
    SkillLibrary,
    SkillRef,
    substitute,
)

OUTCOMES = ("succeeded", "failed")
MAX_NODES = 2000  # skill uses in one program, after expanding composites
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
    transitions: tuple[tuple[str, str, str], ...] = ()  # (state, event, target), in order
    monitors: tuple[MonitorPlan, ...] = ()
    ends_on: frozenset[str] = frozenset()
    fails_on: frozenset[str] = frozenset()

    def events(self) -> set[str]:
        """Events this node can report to its parent."""
        own = {m.event for m in self.monitors}
        completes = (
            self.kind in ("move_to", "move_to_rotational", "sequence")
            or bool(self.ends_on)
            or (self.kind == "state_graph" and any(t == "succeeded" for *_, t in self.transitions))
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
    known = set(library.names())
    for i, prototype in enumerate(doc.skills):
        if prototype.name in known:
            raise ProgramError(
                f"program.skills[{i}].name",
                f"{prototype.name!r} is a library skill; clone it under a new "
                "name instead (prototype: " + prototype.name + ")",
            )
        known.add(prototype.name)
    skills = library.with_local(doc.skills)
    planner = _Planner(skills, frame_names)
    root = planner.node(doc.root, {}, "program.root")
    return ProgramPlan(doc.name, root, doc.timeout)


class _Planner:
    def __init__(self, library: SkillLibrary, frame_names: list[str]) -> None:
        self.library = library
        self.frames = frame_names
        self.depth = 0
        self.count = 0

    def node(self, ref: SkillRef, scope: dict[str, Any], path: str) -> NodePlan:
        self.count += 1
        if self.count > MAX_NODES:
            raise ProgramError(path, f"the program has more than {MAX_NODES} skill uses")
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
            if isinstance(value, Axis):  # passed down from a parent: check it again as text
                value = ("-" if value[1] < 0 else "") + value[0]
            checked[name] = spec.check(value, where)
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
            self.check_kind_parameters(skill, path)
            node = NodePlan(**common)  # type: ignore[arg-type]
            self.check_events(node, path)
            return node
        if skill.kind in ("sequence", "concurrency"):
            if not skill.children:
                raise ProgramError(f"{path}.children", f"a {skill.kind} needs at least one child")
            children = tuple(
                self.node(c, values, f"{path}.children[{i}]") for i, c in enumerate(skill.children)
            )
            if skill.kind == "sequence":
                for i, c in enumerate(skill.children):
                    if c.priority != 0:
                        raise ProgramError(
                            f"{path}.children[{i}].priority",
                            "priorities order the children of a concurrency; "
                            "a sequence runs one child at a time",
                        )
            node = NodePlan(**common, children=children)  # type: ignore[arg-type]
            self.check_control_errors(node, path)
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
        for name in skill.states:
            if name in OUTCOMES:
                raise ProgramError(
                    f"{path}.states.{name}", f"{name!r} is an outcome, not a state name"
                )
        states = {
            name: self.node(ref, values, f"{path}.states.{name}")
            for name, ref in skill.states.items()
        }
        if skill.initial not in states:
            raise ProgramError(
                f"{path}.initial", f"{skill.initial!r} is not a state; known: {', '.join(states)}"
            )
        transitions: list[tuple[str, str, str]] = []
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
            if any(src == t.source and ev == t.event for src, ev, _ in transitions):
                raise ProgramError(
                    where, f"state {t.source!r} already has a transition on {t.event!r}"
                )
            transitions.append((t.source, t.event, t.target))
        reachable, todo = {skill.initial}, deque([skill.initial])
        while todo:
            state = todo.popleft()
            for source, _, target in transitions:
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
            if not any(source == name for source, _, _ in transitions):
                raise ProgramError(
                    f"{path}.states.{name}", f"state {name!r} has no transition out of it"
                )
        node = NodePlan(**common, states=states, initial=skill.initial,
                        transitions=tuple(transitions))  # fmt: skip
        return node

    def check_events(self, node: NodePlan, path: str) -> None:
        own = {m.event for m in node.monitors}
        for which, events in (("ends_on", node.ends_on), ("fails_on", node.fails_on)):
            for event in sorted(events):
                if event == DONE:
                    raise ProgramError(
                        f"{path}.{which}",
                        f"{DONE!r} is what a skill reports when it ends; list monitor events here",
                    )
                if event not in own:
                    raise ProgramError(
                        f"{path}.{which}", f"no monitor of skill {node.skill!r} fires {event!r}"
                    )
        if node.kind != "concurrency":
            for m in node.monitors:
                if m.kind == "control_error":
                    raise ProgramError(
                        f"{m.path}.kind", "a control_error monitor watches a child of a concurrency"
                    )

    def check_control_errors(self, node: NodePlan, path: str) -> None:
        children = [c.skill for c in node.children]
        for m in node.monitors:
            if m.kind != "control_error":
                continue
            name = m.fields["constraint"]
            matches = [c for c in node.children if c.skill == name]
            if len(matches) != 1 or matches[0].kind not in KIND_PARAMETERS:
                raise ProgramError(
                    f"{m.path}.constraint",
                    f"{name!r} must name exactly one elementary child; children: "
                    f"{', '.join(children)}",
                )

    def check_kind_parameters(self, skill: ResolvedSkill, path: str) -> None:
        """An elementary kind needs its parameters, of their types (a clone may add more)."""
        for name, kind in KIND_PARAMETERS[skill.kind].items():
            spec = skill.parameters.get(name)
            if spec is None or spec.type is not kind:
                raise ProgramError(
                    f"{path}.skill",
                    f"skill {skill.name!r} of kind {skill.kind!r} "
                    f"needs a parameter {name!r} of type {kind}",
                )

    def monitor(self, spec: dict[str, Any], scope: dict[str, Any], path: str) -> MonitorPlan:
        kind = spec["kind"]
        fields: dict[str, Any] = {}
        for key, field_spec in _monitor_fields(kind).items():
            raw = spec.get(key)
            if raw is None:
                if key == "frame":
                    continue
                raise ProgramError(f"{path}.{key}", f"a {kind} monitor needs {key!r}")
            value = substitute(raw, scope, f"{path}.{key}")
            if isinstance(value, Axis):
                value = ("-" if value[1] < 0 else "") + value[0]
            fields[key] = field_spec.check(value, f"{path}.{key}")
        frame = fields.get("frame")
        if frame is not None and frame not in self.frames:
            raise ProgramError(
                f"{path}.frame", f"unknown frame {frame!r}; known: {', '.join(self.frames)}"
            )
        return MonitorPlan(path, kind, spec["event"], fields)


_NUMBER = ParameterSpec(type=ParameterType.NUMBER, minimum=0.0)
_FRAME = ParameterSpec(type=ParameterType.FRAME)


def _monitor_fields(kind: str) -> dict[str, ParameterSpec]:
    """The fields each monitor kind reads, checked like parameters."""
    linear = ParameterSpec(type=ParameterType.AXIS)
    rotation = ParameterSpec(type=ParameterType.ROTATION_AXIS)
    return {
        "force_threshold": {"axis": linear, "threshold": _NUMBER, "frame": _FRAME},
        "torque_threshold": {"axis": rotation, "threshold": _NUMBER, "frame": _FRAME},
        "position_reached": {"position": ParameterSpec(type=ParameterType.VECTOR3),
                             "threshold": _NUMBER, "frame": _FRAME},
        "orientation_reached": {"rpy": ParameterSpec(type=ParameterType.RPY),
                                "threshold": _NUMBER, "frame": _FRAME},
        "duration": {"seconds": _NUMBER},
        "control_error": {"constraint": ParameterSpec(type=ParameterType.TEXT),
                          "threshold": _NUMBER},
        "model_error_below": {"model": ParameterSpec(type=ParameterType.TEXT),
                              "threshold": _NUMBER},
        "external": {},
        "fault": {"threshold": _NUMBER},
    }[kind]  # fmt: skip


_T = ParameterType
KIND_PARAMETERS: dict[str, dict[str, ParameterType]] = {
    "move": {"axis": _T.AXIS, "speed": _T.NUMBER, "frame": _T.FRAME},
    "move_rotational": {"axis": _T.ROTATION_AXIS, "speed": _T.NUMBER, "frame": _T.FRAME},
    "move_to": {"position": _T.VECTOR3, "frame": _T.FRAME, "max_speed": _T.NUMBER,
                "gain": _T.NUMBER, "tolerance": _T.NUMBER},
    "move_to_rotational": {"rpy": _T.RPY, "frame": _T.FRAME, "max_speed": _T.NUMBER,
                           "gain": _T.NUMBER, "tolerance": _T.NUMBER},
    "push": {"axis": _T.AXIS, "force": _T.NUMBER, "gain": _T.NUMBER, "max_speed": _T.NUMBER,
             "frame": _T.FRAME},
    "push_rotational": {"axis": _T.ROTATION_AXIS, "torque": _T.NUMBER, "gain": _T.NUMBER,
                        "max_speed": _T.NUMBER, "frame": _T.FRAME},
    "hold_pose": {"gain": _T.NUMBER},
    "synthesize": {"model": _T.TEXT, "controller": _T.TEXT, "u_max": _T.NUMBER,
                   "x0_position": _T.NUMBER, "x0_velocity": _T.NUMBER,
                   "x0_acceleration": _T.NUMBER, "x0_jerk": _T.NUMBER, "rho": _T.NUMBER,
                   "theta_max": _T.NUMBER},
    "excite": {"axis": _T.AXIS, "speed": _T.NUMBER, "min_hold": _T.NUMBER,
               "max_hold": _T.NUMBER, "seed": _T.NUMBER, "frame": _T.FRAME},
}  # fmt: skip
