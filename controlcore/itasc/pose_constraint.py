"""Cartesian pose constraint: a tool frame relative to a target pose in the world."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from controlcore.errors import UnknownNameError
from controlcore.robots.kinematics import RobotKinematics

Vector = NDArray[np.float64]

POSE_AXES = ("x", "y", "z", "rx", "ry", "rz")


class PoseConstraint:
    """Feature ``y = [p - p_d; log3(R R_d')]`` in world-aligned axes, reference ``y = 0``.

    Position in [m], orientation as a rotation vector [rad] (no gimbal lock). The Jacobian is
    the frame Jacobian in world-aligned axes, which is exact for the position rows and the
    first-order rate of the rotation vector near the target.
    """

    def __init__(self, frame: str, target: pin.SE3, axes: Sequence[str] = POSE_AXES) -> None:
        unknown = [a for a in axes if a not in POSE_AXES]
        if unknown:
            raise UnknownNameError("pose axis", unknown[0], POSE_AXES)
        self.frame = frame
        self.target = target
        self.axes = tuple(axes)
        self.rows = np.array([POSE_AXES.index(a) for a in self.axes])
        self._all_axes = self.axes == POSE_AXES
        self._p_target = np.array(target.translation)
        self._r_target_t = np.array(target.rotation.T)

    def feature(self, kin: RobotKinematics) -> Vector:
        """Current feature value ``y`` on all six axes, shape (6,)."""
        position, rotation = kin.placement(self.frame)
        y = np.empty(6)
        y[:3] = position - self._p_target
        y[3:] = pin.log3(rotation @ self._r_target_t)
        return y

    def jacobian(self, kin: RobotKinematics) -> Vector:
        """``dy/dq`` on the selected axes, shape (len(axes), nv)."""
        jac = kin.jacobian(self.frame)
        return jac if self._all_axes else jac[self.rows]
