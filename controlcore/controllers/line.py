"""A point-to-point move as one axis: a one-axis position controller (the ARF, the trapezoid)
drives the tool along the straight line from where it was at entry to the target; the rest
of the pose (the distance off that line, the orientation) is held proportionally.

It controls a pose feature: measurement ``[p; o]`` (position in the frame [m], orientation
error [rad]), reference ``[p_target; 0]``; the output is the pose rate (6,).
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from controlcore.controllers.base import Controller

Vector = NDArray[np.float64]


class StraightLineController:
    """along: a controller of one position (measurement, reference and output of shape (1,));
    gain [1/s]: proportional gain off the line and on the orientation."""

    def __init__(self, along: Controller, gain: float) -> None:
        if not (math.isfinite(gain) and gain >= 0.0):
            raise ValueError(f"gain must be >= 0, got {gain}")
        self.along = along
        self.gain = gain
        self._start: Vector | None = None
        self._target: Vector | None = None
        self._direction = np.zeros(3)
        self._distance = 0.0

    def reset(self) -> None:
        self.along.reset()
        self._start = None

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        position, target = measurement[:3], reference[:3]
        if self._start is None or self._target is None or np.any(target != self._target):
            self._plan(position, target)
        assert self._start is not None
        d = self._direction
        progress = float(d @ (position - self._start))
        rate = np.empty(6)
        speed = float(self.along.update(np.array([progress]), np.array([self._distance]), dt)[0])
        off_line = (target - position) - d * float(d @ (target - position))
        rate[:3] = speed * d + self.gain * off_line
        rate[3:] = self.gain * (reference[3:] - measurement[3:])
        return rate

    def _plan(self, position: Vector, target: Vector) -> None:
        """A new line from ``position`` to ``target`` (at entry, or when the target moves)."""
        self._start, self._target = position.copy(), target.copy()
        delta = target - position
        self._distance = math.sqrt(float(delta @ delta))
        self._direction = delta / self._distance if self._distance > 1e-9 else np.zeros(3)
        self.along.reset()
