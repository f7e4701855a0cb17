"""Forward kinematics and frame Jacobians through Pinocchio."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from controlcore.errors import ConfigurationError, UnknownNameError
from controlcore.robots.description import RobotDescription
from controlcore.robots.profile import RobotProfile

Vector = NDArray[np.float64]

TCP_FRAME = "tcp"
SENSOR_FRAME = "ft_sensor"


def tool_offset(profile: RobotProfile) -> pin.SE3:
    """Flange -> tool centre point: along the flange z axis by the tool length."""
    return pin.SE3(np.eye(3), np.array([0.0, 0.0, profile.tool.length]))


_WORLD_ALIGNED = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED


def _frozen(a: Vector) -> Vector:
    """A read-only copy: cached results are shared, so nobody may change them in place."""
    out = np.array(a)
    out.flags.writeable = False
    return out


def quat_wxyz(rotation: Vector) -> Vector:
    """Unit quaternion [w, x, y, z] of a rotation matrix (3, 3)."""
    q = pin.Quaternion(rotation)
    return np.array([q.w, q.x, q.y, q.z])


class RobotKinematics:
    """Pinocchio model of one robot with the frames ``ft_sensor`` (flange) and ``tcp`` added.

    Call :meth:`update` once per control tick; :meth:`pose` and :meth:`jacobian` then read the
    cached results for any frame.
    """

    def __init__(self, description: RobotDescription, profile: RobotProfile) -> None:
        self.model = pin.buildModelFromXML(description.urdf_xml)
        if self.model.nq != len(profile.home):
            raise ConfigurationError(
                f"profile {profile.name}: home has {len(profile.home)} joints, "
                f"the URDF has {self.model.nq}"
            )
        flange = self.model.getFrameId(profile.flange_frame, pin.FrameType.BODY)  # the link
        if flange >= len(self.model.frames):
            raise UnknownNameError("flange frame", profile.flange_frame, self.frame_names())
        flange_frame = self.model.frames[flange]
        for name, offset in ((SENSOR_FRAME, pin.SE3.Identity()), (TCP_FRAME, tool_offset(profile))):
            self.model.addFrame(
                pin.Frame(
                    name,
                    flange_frame.parentJoint,
                    flange,
                    flange_frame.placement * offset,
                    pin.FrameType.OP_FRAME,
                )
            )
        self.data = self.model.createData()
        self.joint_names = tuple(self.model.names[1:])
        self.lower = np.array(self.model.lowerPositionLimit, dtype=float)  # shape (nq,)
        self.upper = np.array(self.model.upperPositionLimit, dtype=float)  # shape (nq,)
        self._ids: dict[str, int] = {}
        self._placements: dict[str, tuple[Vector, Vector]] = {}  # of the last update
        self._jacobians: dict[str, Vector] = {}  # of the last update
        self.revision = 0  # counts updates, for callers that cache per update

    @property
    def nq(self) -> int:
        return int(self.model.nq)

    @property
    def nv(self) -> int:
        return int(self.model.nv)

    def frame_names(self) -> list[str]:
        return [f.name for f in self.model.frames]

    def frame_id(self, name: str) -> int:
        fid = self._ids.get(name)
        if fid is None:
            if not self.model.existFrame(name):
                raise UnknownNameError("frame", name, self.frame_names())
            fid = self._ids[name] = int(self.model.getFrameId(name))
        return fid

    def update(self, q: Vector) -> None:
        """Compute all frame placements and joint Jacobians at ``q`` (shape (nq,))."""
        pin.computeJointJacobians(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        self._placements.clear()
        self._jacobians.clear()
        self.revision += 1

    def pose(self, frame: str) -> pin.SE3:
        """World pose of ``frame`` at the last :meth:`update` (a copy)."""
        return pin.SE3(self.data.oMf[self.frame_id(frame)])

    def placement(self, frame: str) -> tuple[Vector, Vector]:
        """World position (3,) and rotation matrix (3, 3) of ``frame`` at the last update
        (read-only copies, computed once per update and shared by every caller)."""
        cached = self._placements.get(frame)
        if cached is None:
            oMf = self.data.oMf[self.frame_id(frame)]
            cached = self._placements[frame] = (_frozen(oMf.translation), _frozen(oMf.rotation))
        return cached

    def jacobian(self, frame: str) -> Vector:
        """Frame Jacobian, shape (6, nv): [linear; angular] velocity of the frame origin,
        expressed in world-aligned axes, at the last :meth:`update` (read-only, shared)."""
        cached = self._jacobians.get(frame)
        if cached is None:
            cached = pin.getFrameJacobian(
                self.model, self.data, self.frame_id(frame), _WORLD_ALIGNED
            )
            cached.flags.writeable = False  # a fresh array, shared from now on
            self._jacobians[frame] = cached
        return cached

    def forward(self, q: Vector, frame: str) -> pin.SE3:
        """Convenience: update at ``q`` and return the pose of ``frame``."""
        self.update(q)
        return self.pose(frame)
