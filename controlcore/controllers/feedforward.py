"""Feedforward passthrough: the reference is the rate (for velocity constraints)."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class FeedforwardController:
    def reset(self) -> None:
        """Stateless; present for the controller interface."""

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        return reference
