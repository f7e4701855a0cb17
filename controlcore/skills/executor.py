"""The executor: runs a program plan in the control loop.

Every node (``nodes``) has the lifecycle enter / tick / exit. A tick collects the active
elementary skills (with their priority path) and evaluates the monitors; events are handled at
the end of the tick, so a transition's new skills act from the next tick on (entered at this
tick's state, which is what "hold the pose at entry" holds). ``tick`` never blocks. Readers on
other threads (stream, 3D view) get snapshots published at the end of each tick, never the
live tree.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
import pinocchio as pin

from controlcore.controllers.ppc import PPCController
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.resolver import group_by_priority
from controlcore.robots.kinematics import TCP_FRAME
from controlcore.skills.nodes import ElementaryNode, Event, Priority, _Tick, make_node
from controlcore.skills.plan import ProgramPlan
from controlcore.skills.skill import SkillStatus, TickContext, TickResult

MAX_FORCE_EVENTS = 2000  # PPC safeguard activations kept per run


class ForceReading(NamedTuple):
    """One tick of an active push skill, as its force constraint saw it."""

    path: str
    entered_at: float  # run time the skill was entered [s]
    t: float  # run time of the reading [s]
    force: float  # measured contact force along the pressing direction [N], pressing positive
    target: float  # the skill's force [N]
    band: float  # the skill's steady tolerance D [N]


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
