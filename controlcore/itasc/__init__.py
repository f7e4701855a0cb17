"""iTaSC: constraints in task space resolved into joint velocities by priority."""

from controlcore.itasc.limits import Scaled, scale_to_box, scale_twist
from controlcore.itasc.pinv import Inverse, invert
from controlcore.itasc.pose_constraint import POSE_AXES, PoseConstraint
from controlcore.itasc.solver import (
    LevelReport,
    PrioritizedSolver,
    Solution,
    SolveReport,
    TaskReport,
    TaskShapeError,
)
from controlcore.itasc.task import Task

__all__ = [
    "POSE_AXES",
    "Inverse",
    "LevelReport",
    "PoseConstraint",
    "PrioritizedSolver",
    "Scaled",
    "Solution",
    "SolveReport",
    "Task",
    "TaskReport",
    "TaskShapeError",
    "invert",
    "scale_to_box",
    "scale_twist",
]
