"""The nodes of a running program: one per skill of the plan, with the lifecycle enter /
tick / exit. A tick walks the tree, collects the active elementary skills with their priority
path and evaluates the monitors; events are handled at the end of the tick, so a transition's
new skills act from the next tick on.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.task import Task
from controlcore.skills.elementary import ElementarySkill, build
from controlcore.skills.monitors import Monitor, MonitorInput, build_monitor
from controlcore.skills.plan import DONE, NodePlan
from controlcore.skills.skill import TickContext

Priority = tuple[int, ...]


@dataclass(frozen=True)
class Event:
    t: float  # run time [s]
    path: str  # the node whose monitor fired (or that completed)
    event: str

    def as_dict(self) -> dict[str, float | str]:
        return {"t": self.t, "path": self.path, "event": self.event}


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
