"""Linear and angular velocity of a tool frame, in object-frame axes [m/s], [rad/s].

The measured value comes from the measured joint velocities; ``Psi`` is the frame Jacobian
rotated into the object frame, so a constraint's rate is the wanted velocity itself.
"""

from __future__ import annotations

from collections.abc import Sequence

from controlcore.itasc.features.base import Vector, select_axes
from controlcore.itasc.frames import ObjectFrame
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

LINEAR_AXES = ("vx", "vy", "vz")
ANGULAR_AXES = ("wx", "wy", "wz")


class _FrameVelocity:
    unit = ""
    _block = slice(0, 3)
    _known: tuple[str, ...] = ()

    def __init__(self, tool: str, frame: ObjectFrame, axes: Sequence[str] | None = None) -> None:
        self.tool = tool
        self.frame = frame
        self.axes, self._rows = select_axes(axes or self._known, self._known, type(self).__name__)
        self._all = self.axes == self._known

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return self.jacobian(kin) @ m.qd

    def jacobian(self, kin: RobotKinematics) -> Vector:
        jac = self.frame.rotation_t @ kin.jacobian(self.tool)[self._block]  # shape (3, nv)
        return jac if self._all else jac[self._rows]


class LinearVelocityFeature(_FrameVelocity):
    unit = "m/s"
    _block = slice(0, 3)
    _known = LINEAR_AXES


class AngularVelocityFeature(_FrameVelocity):
    unit = "rad/s"
    _block = slice(3, 6)
    _known = ANGULAR_AXES
