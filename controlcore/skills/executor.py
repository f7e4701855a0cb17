"""The executor: runs a program plan in the control loop.

Every node has the lifecycle enter / tick / exit. A tick collects the active elementary skills
(with their priority path) and evaluates the monitors; events are handled at the end of the
tick, so a transition's new skills act from the next tick on (entered at this tick's state,
which is what "hold the pose at entry" holds). ``tick`` never blocks.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.resolver import group_by_priority
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import TCP_FRAME
from controlcore.skills.elementary import ElementarySkill, build
from controlcore.skills.monitors import Monitor, MonitorInput, build_monitor
from controlcore.skills.plan import DONE, NodePlan, ProgramPlan
from controlcore.skills.skill import SkillStatus, TickContext, TickResult

Priority = tuple[int, ...]


@dataclass(frozen=True)
class Event:
    t: float  # run time [s]
    path: str  # the node whose monitor fired (or that completed)
    event: str


class _Tick:
    """What one tick gathers while walking the tree."""

    __slots__ = ("ctx", "events", "external", "tasks")

    def __init__(self, ctx: TickContext, external: frozenset[str]) -> None:
        self.ctx = ctx
        self.external = external
        self.tasks: list[tuple[Priority, Task]] = []
        self.events: list[Event] = []


class Node:
    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        self.plan = plan
        self.frames = frames
        self.tool = tool
        self.entered_at = 0.0
        self.monitors: list[Monitor] = []
        self.failed: str | None = None
        self.done = False

    def enter(self, ctx: TickContext) -> None:
        self.entered_at = ctx.t
        self.done = False
        self.failed = None
        self.monitors = [
            build_monitor(m.kind, m.path, m.event, m.fields, self.frames, self.tool)
            for m in self.plan.monitors
        ]

    def exit(self) -> None:
        """Nothing to release by default."""

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        """Collect active skills, evaluate monitors, handle events; returns the events this
        node reports to its parent (its own monitors' events and ``done``)."""
        raise NotImplementedError

    def errors(self) -> dict[str, Callable[[], float]]:
        return {}

    def _own_events(self, tick: _Tick) -> set[str]:
        ctx = tick.ctx
        inputs = MonitorInput(
            ctx.kinematics,
            ctx.measurement,
            ctx.dt,
            ctx.t - self.entered_at,
            tick.external,
            self.errors(),
        )
        fired = set()
        for m in self.monitors:
            if m.update(inputs):
                fired.add(m.event)
                tick.events.append(Event(tick.ctx.t, self.plan.path, m.event))
        failing = fired & self.plan.fails_on
        if failing:
            self.failed = f"{self.plan.path}: event {sorted(failing)[0]!r}"
        elif fired & self.plan.ends_on:
            self.done = True
        return fired

    def active(self) -> list[Node]:
        """This node and its active descendants."""
        return [self]


class ElementaryNode(Node):
    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        super().__init__(plan, frames, tool)
        self.skill: ElementarySkill | None = None

    def enter(self, ctx: TickContext) -> None:
        super().enter(ctx)
        self.skill = build(self.plan.kind, self.plan.path, self.plan.values, self.frames, self.tool)
        self.skill.constraint.enter(ctx.kinematics)

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        skill = self.skill
        if skill is None:
            raise RuntimeError(f"{self.plan.path} ticked before it was entered")
        ctx = tick.ctx
        tick.tasks.append(
            (priority, skill.task(skill.constraint.task(ctx.kinematics, ctx.measurement, ctx.dt)))
        )
        fired = self._own_events(tick)
        if skill.reached():
            self.done = True
        if self.done:
            tick.events.append(Event(tick.ctx.t, self.plan.path, DONE))
            fired.add(DONE)
        return fired


class SequenceNode(Node):
    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        super().__init__(plan, frames, tool)
        self.children = [make_node(c, frames, tool) for c in plan.children]
        self.index = 0

    def enter(self, ctx: TickContext) -> None:
        super().enter(ctx)
        self.index = 0
        self.children[0].enter(ctx)

    def exit(self) -> None:
        if self.index < len(self.children):
            self.children[self.index].exit()

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        child = self.children[self.index]
        child_events = child.tick(tick, priority)
        fired = self._own_events(tick)
        if child.failed:
            self.failed = child.failed
        elif DONE in child_events:
            child.exit()
            self.index += 1
            if self.index == len(self.children):
                self.done = True
            else:
                self.children[self.index].enter(tick.ctx)
        if self.done:
            tick.events.append(Event(tick.ctx.t, self.plan.path, DONE))
            fired.add(DONE)
        return fired

    def active(self) -> list[Node]:
        child = self.children[min(self.index, len(self.children) - 1)]
        return [self, *child.active()]


class ConcurrencyNode(Node):
    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        super().__init__(plan, frames, tool)
        self.children = [make_node(c, frames, tool) for c in plan.children]

    def enter(self, ctx: TickContext) -> None:
        super().enter(ctx)
        for c in self.children:
            c.enter(ctx)

    def exit(self) -> None:
        for c in self.children:
            c.exit()

    def errors(self) -> dict[str, Callable[[], float]]:
        out: dict[str, Callable[[], float]] = {}
        for c in self.children:
            if isinstance(c, ElementaryNode) and c.skill is not None:
                out[c.plan.skill] = c.skill.error
        return out

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        for c in self.children:
            c.tick(tick, (*priority, c.plan.priority))
            if c.failed:
                self.failed = c.failed
        fired = self._own_events(tick)
        if self.done:
            tick.events.append(Event(tick.ctx.t, self.plan.path, DONE))
            fired.add(DONE)
        return fired

    def active(self) -> list[Node]:
        return [self, *(n for c in self.children for n in c.active())]


class StateGraphNode(Node):
    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        super().__init__(plan, frames, tool)
        self.states = {name: make_node(p, frames, tool) for name, p in plan.states.items()}
        self.current = plan.initial or ""

    def enter(self, ctx: TickContext) -> None:
        super().enter(ctx)
        self.current = self.plan.initial or ""
        self.states[self.current].enter(ctx)

    def exit(self) -> None:
        if self.current in self.states:
            self.states[self.current].exit()

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        state = self.states[self.current]
        events = state.tick(tick, priority)
        fired = self._own_events(tick)
        if state.failed:
            self.failed = state.failed
            return fired
        for event in sorted(events):  # deterministic if several fire in one tick
            target = self.plan.transitions.get((self.current, event))
            if target is None:
                continue
            state.exit()
            if target == "failed":
                self.failed = f"{state.plan.path}: event {event!r} leads to 'failed'"
            elif target == "succeeded":
                self.current, self.done = "", True
            else:
                self.current = target
                self.states[target].enter(tick.ctx)
            break
        if self.done:
            tick.events.append(Event(tick.ctx.t, self.plan.path, DONE))
            fired.add(DONE)
        return fired

    def active(self) -> list[Node]:
        state = self.states.get(self.current)
        return [self, *(state.active() if state is not None else [])]


def make_node(plan: NodePlan, frames: FrameRegistry, tool: str) -> Node:
    if plan.kind == "sequence":
        return SequenceNode(plan, frames, tool)
    if plan.kind == "concurrency":
        return ConcurrencyNode(plan, frames, tool)
    if plan.kind == "state_graph":
        return StateGraphNode(plan, frames, tool)
    return ElementaryNode(plan, frames, tool)


class ProgramExecutor:
    """Runs a :class:`ProgramPlan` as the runtime's active skill (the Skill protocol)."""

    def __init__(self, plan: ProgramPlan, frames: FrameRegistry, tool: str = TCP_FRAME) -> None:
        self.plan = plan
        self.root = make_node(plan.root, frames, tool)
        self.events: list[Event] = []
        self._external: set[str] = set()
        self.position_error = math.nan  # the run record reads these of move-to skills
        self.orientation_error = math.nan

    def signal(self, event: str) -> None:
        """An external event (from the API), seen by ``external`` monitors from the next tick."""
        self._external.add(event)

    def enter(self, ctx: TickContext) -> None:
        self.root.enter(ctx)

    def exit(self) -> None:
        self.root.exit()

    def tick(self, ctx: TickContext) -> TickResult:
        tick = _Tick(ctx, frozenset(self._external))
        self.root.tick(tick, ())
        self.events.extend(tick.events)
        if self.root.failed:
            return TickResult(SkillStatus.FAILED, (), self.root.failed)
        if self.root.done:
            return TickResult(SkillStatus.SUCCEEDED, ())
        if ctx.t > self.plan.timeout:
            return TickResult(SkillStatus.FAILED, (), f"timeout after {self.plan.timeout:.1f} s")
        ranks = {key: rank for rank, key in enumerate(sorted({p for p, _ in tick.tasks}))}
        levels = group_by_priority([(ranks[p], task) for p, task in tick.tasks])
        return TickResult(SkillStatus.RUNNING, levels)

    def target_pose(self) -> pin.SE3 | None:
        """Target of the active move-to skill, if one is active (for the 3D view)."""
        for node in self.root.active():
            if isinstance(node, ElementaryNode) and node.skill and node.plan.kind == "move_to":
                frame = node.skill.constraint.feature.frame  # type: ignore[attr-defined]
                position = frame.rotation @ node.skill.constraint.reference + frame.position
                return pin.SE3(np.eye(3), position)
        return None

    def monitor_values(self) -> list[tuple[str, str, float]]:
        """(path, event, current value) of every monitor of the active nodes."""
        return [(m.name, m.event, m.value) for n in self.root.active() for m in n.monitors]
