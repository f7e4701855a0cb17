"""What every feature space provides to a constraint."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Protocol

import numpy as np
from numpy.typing import NDArray

from controlcore.errors import UnknownNameError
from controlcore.itasc.frames import ObjectFrame
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

Vector = NDArray[np.float64]


class Feature(Protocol):
    """A feature space: measured coordinates ``y`` on selected axes and the matrix ``Psi``
    that maps joint velocities to the rate the feature's controller commands.

    For geometric features ``Psi = dy/dq``. For force and torque features the rate is a motion
    (velocity-resolved, admittance style): ``Psi`` maps joint velocities to the tool's linear
    or angular velocity along the axes, and the environment turns motion into force.
    """

    axes: tuple[str, ...]
    unit: str

    def enter(self, kin: RobotKinematics) -> None:
        """Called when the owning skill is entered (captures entry poses)."""
        ...

    def value(self, kin: RobotKinematics, m: Measurement) -> Vector:
        """Measured feature on the selected axes, shape (len(axes),)."""
        ...

    def jacobian(self, kin: RobotKinematics) -> Vector:
        """``Psi``, shape (len(axes), nv)."""
        ...


def select_axes(
    axes: Sequence[str], known: tuple[str, ...], kind: str
) -> tuple[tuple[str, ...], Vector]:
    """Validate an axis subset of a feature space; returns it and the row indices."""
    if not axes:
        raise ValueError(f"{kind} needs at least one axis out of {', '.join(known)}")
    for axis in axes:
        if axis not in known:
            raise UnknownNameError(f"{kind} axis", axis, known)
    if len(set(axes)) != len(axes):
        raise ValueError(f"{kind} axes repeat: {', '.join(axes)}")
    return tuple(axes), np.array([known.index(a) for a in axes])


class FrameAxisFeature:
    """Base of the features whose rate is the tool's linear or angular motion along object-
    frame axes (velocities, forces, torques): ``Psi`` is a block of the frame Jacobian
    rotated into the object frame. Subclasses set the axis names, the block and ``value``."""

    unit = ""
    known_axes: tuple[str, ...] = ()
    block = slice(0, 3)  # rows of the frame Jacobian: 0:3 linear, 3:6 angular

    def __init__(self, tool: str, frame: ObjectFrame, axes: Sequence[str] | None = None) -> None:
        self.tool = tool
        self.frame = frame
        known = self.known_axes
        self.axes, self._rows = select_axes(axes or known, known, type(self).__name__)
        self._all = self.axes == known

    def enter(self, kin: RobotKinematics) -> None:
        self.frame.enter(kin)

    def select(self, y: Vector) -> Vector:
        """World-axes vector (3,) -> object-frame axes, selected axes."""
        if not self.frame.is_world:
            y = self.frame.rotation_t @ y
        return y if self._all else y[self._rows]

    def jacobian(self, kin: RobotKinematics) -> Vector:
        jac = kin.jacobian(self.tool)[self.block]  # shape (3, nv), world axes
        if not self.frame.is_world:
            jac = self.frame.rotation_t @ jac
        return jac if self._all else jac[self._rows]
