"""Linear and angular velocity of a tool frame, in object-frame axes [m/s], [rad/s].

The measured value comes from the measured joint velocities; ``Psi`` is the frame Jacobian
rotated into the object frame, so a constraint's rate is the wanted velocity itself.
"""

from __future__ import annotations

from controlcore.itasc.features.base import FrameAxisFeature, Vector
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

LINEAR_AXES = ("vx", "vy", "vz")
ANGULAR_AXES = ("wx", "wy", "wz")


class _FrameVelocity(FrameAxisFeature):
    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return self.jacobian(kin) @ m.qd


class LinearVelocityFeature(_FrameVelocity):
    unit = "m/s"
    known_axes = LINEAR_AXES
    block = slice(0, 3)


class AngularVelocityFeature(_FrameVelocity):
    unit = "rad/s"
    known_axes = ANGULAR_AXES
    block = slice(3, 6)
