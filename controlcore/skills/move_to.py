"""Move to: drive the tool centre point to a pose with a proportional controller."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from controlcore.controllers.proportional import ProportionalController
from controlcore.errors import RuntimeStateError
from controlcore.itasc.limits import scale_twist
from controlcore.itasc.pose_constraint import PoseConstraint
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import TCP_FRAME
from controlcore.skills.program import MoveToProgram
from controlcore.skills.skill import SkillStatus, TickContext, TickResult

_ZERO6 = np.zeros(6)


class MoveToSkill:
    def __init__(self, program: MoveToProgram, frame: str = TCP_FRAME) -> None:
        self.program = program
        self.frame = frame
        self.controller = ProportionalController(program.gain)
        self.constraint: PoseConstraint | None = None
        self._inside_since: float | None = None
        self.error = np.zeros(6)  # last feature value y (target at 0) [m, rad]
        self._weights = np.ones(6)

    def enter(self, ctx: TickContext) -> None:
        target = self.program.target
        rotation = (
            pin.rpy.rpyToMatrix(*target.rpy)
            if target.rpy is not None
            else ctx.kinematics.pose(self.frame).rotation
        )
        self.constraint = PoseConstraint(
            self.frame, pin.SE3(rotation, np.asarray(target.position, dtype=float))
        )
        self.controller.reset()
        self._inside_since = None

    def tick(self, ctx: TickContext) -> TickResult:
        c = self.constraint
        if c is None:
            raise RuntimeStateError("MoveToSkill.tick before enter")
        y = c.feature(ctx.kinematics)
        self.error = y
        tol = self.program.tolerance
        p_err, r_err = _norm(y[:3]), _norm(y[3:])
        inside = p_err <= tol.position and r_err <= tol.orientation
        if inside:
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
                f"{p_err * 1e3:.1f} mm, orientation error {math.degrees(r_err):.2f} deg",
            )
        rate = self.controller.update(y, _ZERO6, ctx.dt)
        rate = scale_twist(rate, self.program.max_speed, self.program.max_angular_speed).value
        task = Task("move_to", c.jacobian(ctx.kinematics), rate, self._weights)
        return TickResult(SkillStatus.RUNNING, ((task,),))

    def exit(self) -> None:
        self._inside_since = None


def _norm(v: np.ndarray) -> float:
    return math.sqrt(float(v @ v))
