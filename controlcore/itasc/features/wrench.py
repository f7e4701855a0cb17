"""Force and torque from the F/T sensor, in object-frame axes at the tool point [N], [N m].

The value is the wrench the tool exerts on its environment (pressing along +z of the frame
reads positive f_z), transported from the sensor origin to the tool frame's origin. Force
axes are velocity-resolved: ``Psi`` is the tool's linear (force) or angular (torque) motion
along the axes, so the controller commands a velocity and the contact stiffness turns it into
force.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from controlcore.itasc.features.base import Vector, select_axes
from controlcore.itasc.frames import ObjectFrame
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


class _Wrench:
    unit = ""
    _known: tuple[str, ...] = ()
    _block = slice(0, 3)

    def __init__(self, tool: str, frame: ObjectFrame, axes: Sequence[str] | None = None) -> None:
        self.tool = tool
        self.frame = frame
        self.axes, self._rows = select_axes(axes or self._known, self._known, type(self).__name__)
        self._all = self.axes == self._known

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)

    def _world(self, kin: RobotKinematics, m: Measurement) -> Vector:
        raise NotImplementedError

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        y = self._world(kin, m)
        if not self.frame.is_world:
            y = self.frame.rotation_t @ y
        return y if self._all else y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        jac = kin.jacobian(self.tool)[self._block]
        if not self.frame.is_world:
            jac = self.frame.rotation_t @ jac
        return jac if self._all else jac[self._rows]


class ForceFeature(_Wrench):
    unit = "N"
    _known = FORCE_AXES
    _block = slice(0, 3)

    def _world(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return force_on_environment(kin, m)


class TorqueFeature(_Wrench):
    unit = "N m"
    _known = TORQUE_AXES
    _block = slice(3, 6)

    def _world(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return moment_on_environment(kin, m, self.tool)
