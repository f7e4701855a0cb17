"""Proportional passthrough: ``u = K (reference - measurement)``."""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class ProportionalController:
    """gain: K [1/s] (scalar or per axis); the output is a feature rate (e.g. m/s)."""

    def __init__(self, gain: float | Vector) -> None:
        self.gain = np.asarray(gain, dtype=float)
        if np.any(self.gain < 0.0):
            raise ValueError(f"gain must be >= 0, got {gain}")

    def reset(self) -> None:
        """Stateless; present for the controller interface."""

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        return self.gain * (reference - measurement)
