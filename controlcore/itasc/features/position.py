"""Cartesian position of a tool frame in an object frame: ``y = R_o' (p_tool - p_o)`` [m]."""

from __future__ import annotations

from collections.abc import Sequence

from controlcore.itasc.features.base import Vector, select_axes
from controlcore.itasc.frames import ObjectFrame
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

POSITION_AXES = ("x", "y", "z")


class PositionFeature:
    unit = "m"

    def __init__(self, tool: str, frame: ObjectFrame, axes: Sequence[str] = POSITION_AXES) -> None:
        self.tool = tool
        self.frame = frame
        self.axes, self._rows = select_axes(axes, POSITION_AXES, "position")
        self._all = len(self.axes) == 3 and self.axes == POSITION_AXES

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        position, _ = kin.placement(self.tool)
        frame = self.frame
        y = position if frame.is_world else frame.rotation_t @ (position - frame.position)
        return y.copy() if self._all else y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        jac = kin.jacobian(self.tool)[:3]  # shape (3, nv)
        if not self.frame.is_world:
            jac = self.frame.rotation_t @ jac
        return jac if self._all else jac[self._rows]
