"""Orientation of a tool frame relative to a target orientation in an object frame.

``y = log3(E)`` with ``E = R_rel R_d'`` and ``R_rel = R_o' R_tool``: the rotation vector that
takes the target to the current orientation, in object-frame axes [rad]. Computed on rotation
matrices, so there is no gimbal lock; users give the target as roll, pitch, yaw. The Jacobian
is exact: ``dy/dq = Jlog3(E) E' R_o' J_w``.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from controlcore.itasc import so3
from controlcore.itasc.features.base import Vector, select_axes
from controlcore.itasc.frames import ObjectFrame
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

ORIENTATION_AXES = ("rx", "ry", "rz")


def rpy_matrix(roll: float, pitch: float, yaw: float) -> Vector:
    """Rotation from roll, pitch, yaw [rad] about fixed x, y, z: ``Rz(yaw) Ry(pitch) Rx(roll)``."""
    return np.asarray(pin.rpy.rpyToMatrix(roll, pitch, yaw))


class OrientationFeature:
    unit = "rad"

    def __init__(
        self,
        tool: str,
        frame: ObjectFrame,
        target: Vector | None = None,
        axes: Sequence[str] = ORIENTATION_AXES,
    ) -> None:
        """target: rotation matrix (3, 3) of the wanted tool orientation in the object frame
        (identity if omitted: the tool aligned with the object frame)."""
        self.tool = tool
        self.frame = frame
        self.target = np.eye(3) if target is None else np.asarray(target, dtype=float)
        self._target_t = self.target.T.copy()
        self.axes, self._rows = select_axes(axes, ORIENTATION_AXES, "orientation")
        self._all = self.axes == ORIENTATION_AXES
        self._error = np.eye(3)  # E of the kinematics revision below
        self._revision = -1

    def set_target(self, target: Vector) -> None:
        """New target rotation (3, 3) in the object frame."""
        self.target = np.asarray(target, dtype=float)
        self._target_t = self.target.T.copy()
        self._revision = -1

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)
        self._revision = -1

    def _error_rotation(self, kin: RobotKinematics) -> Vector:
        if self._revision != kin.revision:
            _, rotation = kin.placement(self.tool)
            if not self.frame.is_world:
                rotation = self.frame.rotation_t @ rotation
            self._error = rotation @ self._target_t
            self._revision = kin.revision
        return self._error

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        y = so3.log3(self._error_rotation(kin))
        return y if self._all else y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        error = self._error_rotation(kin)
        omega = kin.jacobian(self.tool)[3:]  # shape (3, nv)
        if not self.frame.is_world:
            omega = self.frame.rotation_t @ omega
        jac = so3.jlog3(error) @ error.T @ omega
        return jac if self._all else jac[self._rows]
