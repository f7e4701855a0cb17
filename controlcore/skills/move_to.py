"""Move to: drive the tool centre point to a pose with a proportional controller on one pose
constraint (position and orientation, top priority)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from controlcore.controllers.proportional import ProportionalController
from controlcore.itasc.constraint import Constraint
from controlcore.itasc.features.orientation import rpy_matrix
from controlcore.itasc.features.pose import PoseFeature
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.limits import scale_twist
from controlcore.robots.kinematics import TCP_FRAME
from controlcore.skills.program import MoveToProgram
from controlcore.skills.skill import SkillStatus, TickContext, TickResult


class MoveToSkill:
    def __init__(
        self, program: MoveToProgram, frames: FrameRegistry | None = None, tool: str = TCP_FRAME
    ) -> None:
        self.program = program
        self.tool = tool
        target = program.target
        self.feature = PoseFeature(
            tool,
            (frames or FrameRegistry()).resolve("world", tool),
            rpy_matrix(*target.rpy) if target.rpy is not None else None,
        )
        self.constraint = Constraint(
            "move_to",
            self.feature,
            ProportionalController(program.gain),
            reference=np.concatenate([np.asarray(target.position, dtype=float), np.zeros(3)]),
        )
        self._inside_since: float | None = None
        self.position_error = math.inf  # [m]
        self.orientation_error = math.inf  # [rad]

    def enter(self, ctx: TickContext) -> None:
        if self.program.target.rpy is None:  # keep the orientation held at the start
            self.feature.set_target(ctx.kinematics.placement(self.tool)[1])
        self.constraint.enter(ctx.kinematics)
        self._inside_since = None

    def target_pose(self) -> pin.SE3:
        return pin.SE3(self.feature.target_rotation, self.constraint.reference[:3].copy())

    def tick(self, ctx: TickContext) -> TickResult:
        task = self.constraint.task(ctx.kinematics, ctx.measurement, ctx.dt)
        error = self.constraint.error()
        self.position_error = _norm(error[:3])
        self.orientation_error = _norm(error[3:])
        tol = self.program.tolerance
        if self.position_error <= tol.position and self.orientation_error <= tol.orientation:
            if self._inside_since is None:
                self._inside_since = ctx.t
            if ctx.t - self._inside_since >= self.program.settle_time:
                return TickResult(SkillStatus.SUCCEEDED, ())
        else:
            self._inside_since = None
        if ctx.t > self.program.timeout:
            return TickResult(
                SkillStatus.FAILED,
                (),
                f"timeout after {self.program.timeout:.1f} s: position error "
                f"{self.position_error * 1e3:.1f} mm, orientation error "
                f"{math.degrees(self.orientation_error):.2f} deg",
            )
        limited = scale_twist(task.rate, self.program.max_speed, self.program.max_angular_speed)
        if limited.scale < 1.0:
            task = task._replace(rate=limited.value)
        return TickResult(SkillStatus.RUNNING, ((task,),))

    def exit(self) -> None:
        self._inside_since = None


def _norm(v: np.ndarray) -> float:
    return math.sqrt(float(v @ v))
