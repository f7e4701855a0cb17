"""Tool gravity compensation: the contact wrench from a raw F/T reading.

The sensor measures everything that acts on the tool below it: contact with the environment
and the tool's own weight (and, while accelerating, its inertia). With the tool's mass and
centre of mass known, the weight is computed for the sensor's current orientation and removed.
"""

from __future__ import annotations

import numpy as np
from numba import njit
from numpy.typing import NDArray

from controlcore.robots.profile import ToolSpec

Vector = NDArray[np.float64]

GRAVITY = np.array([0.0, 0.0, -9.81])  # world [m/s^2]


class ToolGravity:
    def __init__(self, mass: float, center_of_mass: Vector) -> None:
        """mass [kg]; center_of_mass: (3,) in sensor axes [m]."""
        if mass < 0.0:
            raise ValueError(f"tool mass must be >= 0, got {mass}")
        self.mass = mass
        self.center_of_mass = np.asarray(center_of_mass, dtype=float)

    @staticmethod
    def of(tool: ToolSpec) -> ToolGravity:
        return ToolGravity(tool.mass, np.asarray(tool.center_of_mass()))

    def wrench(self, sensor_rotation: Vector) -> Vector:
        """The weight's wrench on the tool in sensor axes (6,), for the sensor orientation
        ``sensor_rotation`` (3, 3, world from sensor)."""
        return _weight(sensor_rotation, self.mass * GRAVITY, self.center_of_mass)

    def contact(self, wrench: Vector, sensor_rotation: Vector) -> Vector:
        """Raw sensor wrench (6,) -> the wrench from contact alone (6,), sensor axes."""
        return wrench - _weight(sensor_rotation, self.mass * GRAVITY, self.center_of_mass)


@njit(cache=True)
def _weight(rotation: Vector, weight: Vector, c: Vector) -> Vector:
    """[R' w; c x R' w]: a force w (world) acting at c (sensor axes), in sensor axes."""
    out = np.empty(6)
    for i in range(3):
        out[i] = (
            rotation[0, i] * weight[0] + rotation[1, i] * weight[1] + rotation[2, i] * weight[2]
        )
    out[3] = c[1] * out[2] - c[2] * out[1]
    out[4] = c[2] * out[0] - c[0] * out[2]
    out[5] = c[0] * out[1] - c[1] * out[0]
    return out
