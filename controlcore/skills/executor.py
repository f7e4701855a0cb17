"""The executor: runs a program plan in the control loop.

Every node has the lifecycle enter / tick / exit. A tick collects the active elementary skills
(with their priority path) and evaluates the monitors; events are handled at the end of the
tick, so a transition's new skills act from the next tick on (entered at this tick's state,
which is what "hold the pose at entry" holds). ``tick`` never blocks. Readers on other threads
(stream, 3D view) get snapshots published at the end of each tick, never the live tree.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from controlcore.controllers.ppc import PPCController
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.resolver import group_by_priority
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import TCP_FRAME
from controlcore.skills.elementary import ElementarySkill, build
from controlcore.skills.monitors import Monitor, MonitorInput, build_monitor
from controlcore.skills.plan import DONE, NodePlan, ProgramPlan
from controlcore.skills.skill import SkillStatus, TickContext, TickResult

Priority = tuple[int, ...]
MAX_FORCE_EVENTS = 2000  # PPC safeguard activations kept per run


@dataclass(frozen=True)
class Event:
    t: float  # run time [s]
    path: str  # the node whose monitor fired (or that completed)
    event: str


class ForceReading(NamedTuple):
    """One tick of an active push skill, as its force constraint saw it."""

    path: str
    entered_at: float  # run time the skill was entered [s]
    t: float  # run time of the reading [s]
    force: float  # measured contact force along the pressing direction [N], pressing positive
    target: float  # the skill's force [N]
    band: float  # the skill's steady tolerance D [N]


class _Tick:
    """What one tick gathers while walking the tree."""

    __slots__ = ("ctx", "events", "external", "tasks")

    def __init__(self, ctx: TickContext, external: tuple[tuple[str, float], ...]) -> None:
        self.ctx = ctx
        self.external = external  # (event, run time raised) of every external event so far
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
        for m in self.monitors:
            m.enter(ctx.kinematics)

    def exit(self) -> None:
        """Nothing to release by default."""

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        """Collect active skills, evaluate monitors, handle events; returns the events this
        node reports to its parent (its own monitors' events and ``done`` when it ends)."""
        raise NotImplementedError

    def errors(self) -> dict[str, Callable[[], float]]:
        return {}

    def _own_events(self, tick: _Tick) -> set[str]:
        ctx = tick.ctx
        since_entry = frozenset(e for e, t in tick.external if t >= self.entered_at)
        inputs = MonitorInput(ctx.kinematics, ctx.measurement, ctx.dt, ctx.t - self.entered_at,
                              since_entry, self.errors(), ctx.board)  # fmt: skip
        fired = set()
        for m in self.monitors:
            if m.update(inputs):
                fired.add(m.event)
                tick.events.append(Event(tick.ctx.t, self.plan.path, m.event))
        failing = fired & self.plan.fails_on
        if failing:
            self.failed = f"{self.plan.path}: event {sorted(failing)[0]!r}"
        elif fired & self.plan.ends_on:
            self._complete(tick, fired)
        return fired

    def _complete(self, tick: _Tick, fired: set[str]) -> None:
        if not self.done:
            self.done = True
            tick.events.append(Event(tick.ctx.t, self.plan.path, DONE))
        fired.add(DONE)

    def active(self) -> list[Node]:
        """This node and its active descendants."""
        return [self]


class ElementaryNode(Node):
    """Stays active after it completes (a reached move-to keeps holding its target)."""

    def __init__(self, plan: NodePlan, frames: FrameRegistry, tool: str) -> None:
        super().__init__(plan, frames, tool)
        self.skill: ElementarySkill | None = None

    def enter(self, ctx: TickContext) -> None:
        super().enter(ctx)
        self.skill = build(self.plan.kind, self.plan.path, self.plan.values, self.frames,
                           self.tool, ctx.board, ctx.dt)  # fmt: skip
        self.skill.constraint.enter(ctx.kinematics)

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        skill = self.skill
        if skill is None:
            raise RuntimeError(f"{self.plan.path} ticked before it was entered")
        ctx = tick.ctx
        if skill.schedule is not None:
            skill.constraint.set_reference(skill.schedule(ctx.t - self.entered_at))
        task = skill.constraint.task(ctx.kinematics, ctx.measurement, ctx.dt)
        tick.tasks.append((priority, skill.task(task)))
        was_done = self.done
        fired = self._own_events(tick)
        if skill.reached() and not was_done:
            self._complete(tick, fired)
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
        if self.done:  # finished: nothing more to do (e.g. inside a concurrency)
            return set()
        child = self.children[self.index]
        child_events = child.tick(tick, priority)
        fired = self._own_events(tick)
        if child.failed:
            self.failed = child.failed
        elif DONE in child_events:
            child.exit()
            if self.index + 1 == len(self.children):
                self._complete(tick, fired)
            else:
                self.index += 1
                self.children[self.index].enter(tick.ctx)
        return fired

    def active(self) -> list[Node]:
        return [self, *self.children[self.index].active()]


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
        if self.done:
            return set()
        for c in self.children:
            c.tick(tick, (*priority, c.plan.priority))
            if c.failed:
                self.failed = c.failed
        return self._own_events(tick)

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
        if not self.done:
            self.states[self.current].exit()

    def tick(self, tick: _Tick, priority: Priority) -> set[str]:
        if self.done:
            return set()
        state = self.states[self.current]
        events = state.tick(tick, priority)
        fired = self._own_events(tick)
        if state.failed:
            self.failed = state.failed
            return fired
        for source, event, target in self.plan.transitions:  # in the order they are declared
            if source != self.current or event not in events:
                continue
            state.exit()
            if target == "failed":
                self.failed = f"{state.plan.path}: event {event!r} leads to 'failed'"
            elif target == "succeeded":
                self._complete(tick, fired)
            else:
                self.current = target
                self.states[target].enter(tick.ctx)
            break
        return fired

    def active(self) -> list[Node]:
        if self.done:
            return [self]
        return [self, *self.states[self.current].active()]


def make_node(plan: NodePlan, frames: FrameRegistry, tool: str) -> Node:
    if plan.kind == "sequence":
        return SequenceNode(plan, frames, tool)
    if plan.kind == "concurrency":
        return ConcurrencyNode(plan, frames, tool)
    if plan.kind == "state_graph":
        return StateGraphNode(plan, frames, tool)
    return ElementaryNode(plan, frames, tool)


def _force_reading(node: ElementaryNode, t: float) -> ForceReading:
    """The reading of an entered push skill (its values are checked: ``axis`` is an Axis)."""
    values = node.plan.values
    sign = values["axis"][1]
    measured = node.skill.constraint.measured if node.skill is not None else np.zeros(1)
    return ForceReading(node.plan.path, node.entered_at, t, sign * float(measured[0]),
                        float(values["force"]), float(values.get("band", 0.0)))  # fmt: skip


def _ranks(paths: set[Priority]) -> dict[Priority, int]:
    """Solver level of every priority path: paths padded with zeros to one length and ranked,
    so a child at priority 0 of a priority-0 composite shares the level of its priority-0
    siblings."""
    width = max((len(p) for p in paths), default=0)
    padded = {p: p + (0,) * (width - len(p)) for p in paths}
    order = {key: rank for rank, key in enumerate(sorted(set(padded.values())))}
    return {p: order[padded[p]] for p in paths}


class ProgramExecutor:
    """Runs a :class:`ProgramPlan` as the runtime's active skill (the Skill protocol)."""

    def __init__(self, plan: ProgramPlan, frames: FrameRegistry, tool: str = TCP_FRAME) -> None:
        self.plan = plan
        self.root = make_node(plan.root, frames, tool)
        self.events: list[Event] = []
        self._signals: list[str] = []  # raised since the last tick
        self._external: list[tuple[str, float]] = []  # (event, run time) of all so far
        self.position_error = math.nan  # the run record reads these of move-to skills
        self.orientation_error = math.nan
        self._monitor_snapshot: list[tuple[str, str, float]] = []
        self._band_snapshot: list[tuple[str, dict[str, float | int]]] = []
        self._force_snapshot: list[ForceReading] = []
        self.force_events: list[dict[str, float | str]] = []  # PPC safeguard activations
        self._seen: dict[str, int] = {}  # activations already copied, per constraint
        self._target_snapshot: pin.SE3 | None = None
        self._active_snapshot: list[tuple[str, str]] = []

    def signal(self, event: str) -> None:
        """An external event; it counts from the next tick on, for ``external`` monitors of
        skills entered before it (control thread only; the runtime queues API calls)."""
        self._signals.append(event)

    def enter(self, ctx: TickContext) -> None:
        self.root.enter(ctx)

    def exit(self) -> None:
        self.root.exit()

    def tick(self, ctx: TickContext) -> TickResult:
        if self._signals:
            self._external.extend((e, ctx.t) for e in self._signals)
            self._signals.clear()
        tick = _Tick(ctx, tuple(self._external))
        self.root.tick(tick, ())
        self.events.extend(tick.events)
        self._publish(ctx.t)
        if self.root.failed:
            return TickResult(SkillStatus.FAILED, (), self.root.failed)
        if self.root.done:
            return TickResult(SkillStatus.SUCCEEDED, ())
        if ctx.t > self.plan.timeout:
            return TickResult(SkillStatus.FAILED, (), f"timeout after {self.plan.timeout:.1f} s")
        ranks = _ranks({p for p, _ in tick.tasks})
        levels = group_by_priority([(ranks[p], task) for p, task in tick.tasks])
        return TickResult(SkillStatus.RUNNING, levels)

    def _publish(self, t: float) -> None:
        """Snapshots for readers on other threads (replaced whole, never mutated)."""
        active = self.root.active()
        self._active_snapshot = [(n.plan.path, n.plan.skill) for n in active]
        self._monitor_snapshot = [(m.name, m.event, m.value) for n in active for m in n.monitors]
        bands = []
        forces = []
        for node in active:
            if isinstance(node, ElementaryNode) and node.skill is not None:
                if node.plan.kind == "push":
                    forces.append(_force_reading(node, t))
                controller = node.skill.constraint.controller
                inner = getattr(controller, "inner", controller)
                if isinstance(inner, PPCController):
                    bands.append((node.plan.path, inner.summary()))
                    self._collect(node.plan.path, inner)
        self._band_snapshot = bands
        self._force_snapshot = forces
        target = None
        for node in active:
            if isinstance(node, ElementaryNode) and node.skill and node.plan.kind == "move_to":
                constraint = node.skill.constraint
                frame = constraint.feature.frame  # type: ignore[attr-defined]
                rotation = frame.rotation @ constraint.feature.target_rotation  # type: ignore[attr-defined]
                position = frame.rotation @ constraint.reference[:3] + frame.position
                target = pin.SE3(np.asarray(rotation), np.asarray(position))
        self._target_snapshot = target

    def target_pose(self) -> pin.SE3 | None:
        """Target of the active move-to skill, if any (for the 3D view; any thread)."""
        return self._target_snapshot

    def _collect(self, path: str, controller: PPCController) -> None:
        """New safeguard activations of ``controller`` into ``force_events`` (capped)."""
        done = self._seen.get(path, 0)
        if done > len(controller.activations):  # the skill was entered again: a new band
            done = 0
        for a in controller.activations[done:]:
            if len(self.force_events) < MAX_FORCE_EVENTS:
                event: dict[str, float | str] = {
                    "path": path, "t": a.t, "safeguard": a.safeguard, "error": a.error,
                    "bound": a.bound, "a": a.a,
                }  # fmt: skip
                self.force_events.append(event)
        self._seen[path] = len(controller.activations)

    def bands(self) -> list[tuple[str, dict[str, float | int]]]:
        """(path, band state) of every active PPC force constraint (any thread)."""
        return self._band_snapshot

    def active_nodes(self) -> list[tuple[str, str]]:
        """(path, skill name) of the active nodes at the last tick, root first (any thread)."""
        return self._active_snapshot

    def force_readings(self) -> list[ForceReading]:
        """The active push skills' forces at the last tick (any thread)."""
        return self._force_snapshot

    def monitor_values(self) -> list[tuple[str, str, float]]:
        """(path, event, value) of every active monitor at the last tick (any thread)."""
        return self._monitor_snapshot
