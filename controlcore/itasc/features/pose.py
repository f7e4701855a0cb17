"""Pose of a tool frame relative to a target pose in an object frame: position and
orientation in one feature (any subset of x, y, z, rx, ry, rz).

``y = [R_o' (p_tool - p_o); log3(E)]`` with ``E = R_o' R_tool R_d'`` (see the position and
orientation features); one constraint instead of two for "move to" and "hold pose".
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from controlcore.itasc import so3
from controlcore.itasc.features.base import Vector, select_axes
from controlcore.itasc.frames import ObjectFrame
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

POSE_AXES = ("x", "y", "z", "rx", "ry", "rz")


class PoseFeature:
    unit = "m, rad"

    def __init__(
        self,
        tool: str,
        frame: ObjectFrame,
        target_rotation: Vector | None = None,
        axes: Sequence[str] = POSE_AXES,
        hold_entry_orientation: bool = False,
    ) -> None:
        """target_rotation: wanted tool orientation (3, 3) in the object frame (identity if
        omitted); hold_entry_orientation: instead, keep the orientation the tool has when the
        skill is entered. The wanted position is the constraint's reference on x, y, z."""
        self.hold_entry_orientation = hold_entry_orientation
        self.tool = tool
        self.frame = frame
        self.axes, self._rows = select_axes(axes, POSE_AXES, "pose")
        self._all = self.axes == POSE_AXES
        self.set_target(np.eye(3) if target_rotation is None else target_rotation)
        self._y = np.zeros(6)
        self._jac = np.zeros((6, 0))

    def set_target(self, rotation: Vector) -> None:
        self.target_rotation = np.asarray(rotation, dtype=float)
        self._target_t = self.target_rotation.T.copy()
        self._revision = -1

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)
        if self.hold_entry_orientation:
            self.set_target(self.frame.rotation_t @ kin.placement(self.tool)[1])
        self._revision = -1

    def _update(self, kin: RobotKinematics) -> None:
        """Value and Jacobian on all six axes, once per kinematics update."""
        if self._revision == kin.revision:
            return
        position, rotation = kin.placement(self.tool)
        frame = self.frame
        self._y, self._jac = so3.pose_feature(
            position, rotation, kin.jacobian(self.tool), frame.rotation_t, frame.position,
            self._target_t,
        )  # fmt: skip
        self._revision = kin.revision

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        self._update(kin)
        return self._y if self._all else self._y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        self._update(kin)
        return self._jac if self._all else self._jac[self._rows]
