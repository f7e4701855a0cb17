"""iTaSC: constraints in task space resolved into joint velocities by priority."""

from controlcore.itasc.constraint import Constraint
from controlcore.itasc.frames import EntryFrame, FrameRegistry, ObjectFrame
from controlcore.itasc.limits import Scaled, scale_twist
from controlcore.itasc.resolver import Resolution, TaskSpaceResolver, group_by_priority
from controlcore.itasc.solver import (
    LevelReport,
    PrioritizedSolver,
    Solution,
    SolveReport,
    TaskReport,
)
from controlcore.itasc.stacking import TaskShapeError
from controlcore.itasc.task import Task

__all__ = [
    "Constraint",
    "EntryFrame",
    "FrameRegistry",
    "LevelReport",
    "ObjectFrame",
    "PrioritizedSolver",
    "Resolution",
    "Scaled",
    "Solution",
    "SolveReport",
    "Task",
    "TaskReport",
    "TaskShapeError",
    "TaskSpaceResolver",
    "group_by_priority",
    "scale_twist",
]
