"""Force and torque from the F/T sensor, in object-frame axes at the tool point [N], [N m].

The value is the wrench the tool exerts on its environment (pressing along +z of the frame
reads positive f_z), transported from the sensor origin to the tool frame's origin. Force
axes are velocity-resolved: ``Psi`` is the tool's linear (force) or angular (torque) motion
along the axes, so the controller commands a velocity and the contact stiffness turns it into
force.
"""

from __future__ import annotations

import numpy as np

from controlcore.itasc.features.base import FrameAxisFeature, Vector
from controlcore.robots.kinematics import SENSOR_FRAME, RobotKinematics
from controlcore.sim.cell import Measurement

FORCE_AXES = ("fx", "fy", "fz")
TORQUE_AXES = ("mx", "my", "mz")


def cross(a: Vector, b: Vector) -> Vector:
    """``a x b`` for 3-vectors (``np.cross`` costs ten times as much on arrays this small)."""
    return np.array(
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    )


def force_on_environment(kin: RobotKinematics, m: Measurement) -> Vector:
    """Force (world axes) the tool exerts on its environment; the sensor measures the force
    acting on the tool, in sensor axes."""
    _, sensor_rotation = kin.placement(SENSOR_FRAME)
    return -(sensor_rotation @ m.wrench[:3])


def moment_on_environment(kin: RobotKinematics, m: Measurement, tool: str) -> Vector:
    """Moment (world axes) the tool exerts on its environment, about the origin of ``tool``."""
    sensor_position, sensor_rotation = kin.placement(SENSOR_FRAME)
    tool_position, _ = kin.placement(tool)
    force = -(sensor_rotation @ m.wrench[:3])
    return -(sensor_rotation @ m.wrench[3:]) + cross(sensor_position - tool_position, force)


class ForceFeature(FrameAxisFeature):
    unit = "N"
    known_axes = FORCE_AXES
    block = slice(0, 3)

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return self.select(force_on_environment(kin, m))


class TorqueFeature(FrameAxisFeature):
    unit = "N m"
    known_axes = TORQUE_AXES
    block = slice(3, 6)

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return self.select(moment_on_environment(kin, m, self.tool))
