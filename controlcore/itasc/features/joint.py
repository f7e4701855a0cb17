"""Joint positions [rad]: ``y = q[joints]``, ``Psi`` = the matching rows of the identity."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from controlcore.errors import UnknownNameError
from controlcore.itasc.features.base import Vector
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement


class JointPositionFeature:
    unit = "rad"

    def __init__(self, kin: RobotKinematics, joints: Sequence[str]) -> None:
        if not joints:
            raise ValueError("joint position feature needs at least one joint")
        for name in joints:
            if name not in kin.joint_names:
                raise UnknownNameError("joint", name, kin.joint_names)
        self.axes = tuple(joints)
        self._index = np.array([kin.joint_names.index(j) for j in joints])
        self._jacobian = np.eye(kin.nv)[self._index]

    def enter(self, kin: RobotKinematics) -> None:
        """Nothing to capture."""

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        return m.q[self._index]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        return self._jacobian
