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


def wrench_at(kin: RobotKinematics, m: Measurement, tool: str) -> tuple[Vector, Vector]:
    """Force and moment (world axes) the tool exerts on its environment, moment about the
    origin of ``tool``. The sensor measures the wrench acting on the tool, in sensor axes."""
    sensor_position, sensor_rotation = kin.placement(SENSOR_FRAME)
    tool_position, _ = kin.placement(tool)
    force = -(sensor_rotation @ m.wrench[:3])
    moment = -(sensor_rotation @ m.wrench[3:]) + np.cross(sensor_position - tool_position, force)
    return force, moment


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

    def _part(self, force: Vector, moment: Vector) -> Vector:
        raise NotImplementedError

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        y = self.frame.rotation_t @ self._part(*wrench_at(kin, m, self.tool))
        return y if self._all else y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        jac = self.frame.rotation_t @ kin.jacobian(self.tool)[self._block]
        return jac if self._all else jac[self._rows]


class ForceFeature(_Wrench):
    unit = "N"
    _known = FORCE_AXES
    _block = slice(0, 3)

    def _part(self, force: Vector, moment: Vector) -> Vector:
        return force


class TorqueFeature(_Wrench):
    unit = "N m"
    _known = TORQUE_AXES
    _block = slice(3, 6)

    def _part(self, force: Vector, moment: Vector) -> Vector:
        return moment
