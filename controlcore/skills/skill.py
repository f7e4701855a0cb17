"""The skill lifecycle the executor drives: ``enter`` once, ``tick`` every cycle, ``exit`` once."""

from __future__ import annotations

import enum
from collections.abc import Sequence
from typing import NamedTuple, Protocol

from controlcore.itasc.task import Task
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement
from controlcore.skills.board import Board


class SkillStatus(enum.Enum):
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"


class TickContext(NamedTuple):
    """What a skill may read in one control tick (kinematics already updated at ``q``)."""

    t: float  # time since the start of the run [s]
    dt: float  # control period [s]
    measurement: Measurement
    kinematics: RobotKinematics
    board: Board | None = None  # what the run shares with its host (models, controllers)


class TickResult(NamedTuple):
    status: SkillStatus
    levels: Sequence[Sequence[Task]]  # tasks by priority, highest first
    reason: str = ""


class Skill(Protocol):
    def enter(self, ctx: TickContext) -> None: ...

    def tick(self, ctx: TickContext) -> TickResult:
        """Must not block: compute this cycle's tasks and status."""
        ...

    def exit(self) -> None: ...
