"""Move to: drive the tool centre point to a pose, with a proportional controller on a
position and an orientation constraint (both on the top priority)."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from controlcore.controllers.proportional import ProportionalController
from controlcore.itasc.constraint import Constraint
from controlcore.itasc.features.orientation import OrientationFeature, rpy_matrix
from controlcore.itasc.features.position import PositionFeature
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
        world = (frames or FrameRegistry()).resolve("world", tool)
        target = program.target
        self.position = Constraint(
            "move_to.position",
            PositionFeature(tool, world),
            ProportionalController(program.gain),
            reference=np.asarray(target.position, dtype=float),
        )
        self.orientation_feature = OrientationFeature(
            tool, world, rpy_matrix(*target.rpy) if target.rpy is not None else None
        )
        self.orientation = Constraint(
            "move_to.orientation", self.orientation_feature, ProportionalController(program.gain)
        )
        self.tool = tool
        self._inside_since: float | None = None
        self.position_error = math.inf  # [m]
        self.orientation_error = math.inf  # [rad]

    def enter(self, ctx: TickContext) -> None:
        if self.program.target.rpy is None:  # keep the orientation held at the start
            self.orientation_feature.set_target(ctx.kinematics.placement(self.tool)[1])
        for c in (self.position, self.orientation):
            c.enter(ctx.kinematics)
        self._inside_since = None

    def target_pose(self) -> pin.SE3:
        return pin.SE3(self.orientation_feature.target, self.position.reference)

    def tick(self, ctx: TickContext) -> TickResult:
        kin, m = ctx.kinematics, ctx.measurement
        p_task = self.position.task(kin, m, ctx.dt)
        r_task = self.orientation.task(kin, m, ctx.dt)
        self.position_error = _norm(self.position.error())
        self.orientation_error = _norm(self.orientation.measured)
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
        twist = np.concatenate((p_task.rate, r_task.rate))
        scale = scale_twist(twist, self.program.max_speed, self.program.max_angular_speed).scale
        if scale < 1.0:
            p_task = p_task._replace(rate=p_task.rate * scale)
            r_task = r_task._replace(rate=r_task.rate * scale)
        return TickResult(SkillStatus.RUNNING, ((p_task, r_task),))

    def exit(self) -> None:
        self._inside_since = None


def _norm(v: np.ndarray) -> float:
    return math.sqrt(float(v @ v))
