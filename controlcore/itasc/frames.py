"""Object frames: what a constraint's feature is expressed relative to.

A constraint relates a tool frame of the robot (``tcp``, ``ft_sensor`` or any URDF frame) to an
object frame: the world, a fixed user frame (the plate, a fixture), or the pose the tool held
when the skill was entered. Object frames are fixed during a skill.
"""

from __future__ import annotations

from collections.abc import Mapping

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from controlcore.errors import RuntimeStateError, UnknownNameError
from controlcore.robots.kinematics import RobotKinematics

Vector = NDArray[np.float64]


class ObjectFrame:
    """A fixed frame in the world: position (3,) and rotation (3, 3) of the frame."""

    def __init__(self, name: str, pose: pin.SE3 | None = None) -> None:
        self.name = name
        self._set(pose if pose is not None else pin.SE3.Identity())

    def _set(self, pose: pin.SE3) -> None:
        self.position = np.array(pose.translation)  # shape (3,) [m]
        self.rotation = np.array(pose.rotation)  # shape (3, 3), world from frame
        self.rotation_t = self.rotation.T.copy()  # frame from world
        self.is_world = bool(np.array_equal(self.rotation, np.eye(3)) and not self.position.any())

    def enter(self, kin: RobotKinematics) -> None:
        """Called when the owning skill is entered; fixed frames need nothing."""

    @property
    def pose(self) -> pin.SE3:
        return pin.SE3(self.rotation, self.position)


class EntryFrame(ObjectFrame):
    """The pose of ``tool`` at the moment the skill was entered (for "hold pose")."""

    def __init__(self, tool: str) -> None:
        self.tool = tool
        self._entered = False
        super().__init__(f"entry({tool})")
        # not a pose until entered: a feature read too early yields NaN, which the runtime
        # turns into a fault instead of silently using the world frame
        self.position = np.full(3, np.nan)
        self.rotation = np.full((3, 3), np.nan)
        self.rotation_t = self.rotation.copy()
        self.is_world = False

    def enter(self, kin: RobotKinematics) -> None:
        position, rotation = kin.placement(self.tool)
        self._set(pin.SE3(rotation, position))
        self._entered = True

    @property
    def pose(self) -> pin.SE3:
        if not self._entered:
            raise RuntimeStateError(f"frame {self.name} is read before its skill was entered")
        return super().pose


class FrameRegistry:
    """Named fixed frames of a cell: ``world`` always, plus user frames (``plate`` ...).

    ``entry`` is not stored: :meth:`resolve` makes a new :class:`EntryFrame` each time.
    """

    ENTRY = "entry"

    def __init__(self, frames: Mapping[str, pin.SE3] | None = None) -> None:
        self._frames: dict[str, pin.SE3] = {"world": pin.SE3.Identity()}
        for name, pose in (frames or {}).items():
            self.add(name, pose)

    def add(self, name: str, pose: pin.SE3) -> None:
        if name == self.ENTRY:
            raise ValueError(f"{self.ENTRY!r} is reserved for the pose held at skill entry")
        self._frames[name] = pin.SE3(pose)

    def names(self) -> list[str]:
        return [*self._frames, self.ENTRY]

    def resolve(self, name: str, tool: str) -> ObjectFrame:
        if name == self.ENTRY:
            return EntryFrame(tool)
        pose = self._frames.get(name)
        if pose is None:
            raise UnknownNameError("object frame", name, self.names())
        return ObjectFrame(name, pose)
