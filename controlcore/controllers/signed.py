"""Run a one-axis force controller in the pressing direction of a signed axis."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from controlcore.controllers.base import Controller

Vector = NDArray[np.float64]


class PressingDirection:
    """Force controllers think in "pressing positive": along ``-z`` the feature reads a
    negative force when pressing, so measurement and reference are mirrored in and the
    commanded rate mirrored out."""

    def __init__(self, inner: Controller, sign: float) -> None:
        self.inner = inner
        self.sign = sign

    def reset(self) -> None:
        self.inner.reset()

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        s = self.sign
        return s * self.inner.update(s * measurement, s * reference, dt)
