"""First-order impedance (admittance) force control: the baseline PPC is compared against.

The commanded velocity along the pressing direction is the force error through a first-order
low-pass, ``U(s) = C w / (1 + s / w) E(s)`` with compliance C [m/N] and corner frequency w; in
position terms the tool gives way by ``C`` metres per newton of error, with the lag of the
corner frequency. Discretized with the bilinear (Tustin) transform at the control rate.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class ImpedanceController:
    """update(measurement=[f], reference=[f_d], dt) -> [u] on one force axis."""

    def __init__(self, compliance: float = 0.0005, corner_hz: float = 5.0) -> None:
        if compliance <= 0.0 or corner_hz <= 0.0:
            raise ValueError("compliance and corner frequency must be > 0")
        self.compliance = compliance  # [m/N]
        self.corner = 2.0 * math.pi * corner_hz  # [rad/s]
        self.reset()

    def reset(self) -> None:
        self._e_prev = 0.0
        self._u_prev = 0.0
        self._dt: float | None = None
        self._coef = (0.0, 0.0)

    def _coefficients(self, dt: float) -> tuple[float, float]:
        """u[k] = alpha u[k-1] + beta (e[k] + e[k-1]) from Tustin's s = 2/T (z-1)/(z+1)."""
        if dt != self._dt:
            k = 2.0 / dt
            w = self.corner
            self._coef = ((k - w) / (k + w), self.compliance * w * w / (k + w))
            self._dt = dt
        return self._coef

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        e = float(reference[0]) - float(measurement[0])  # positive: press harder
        alpha, beta = self._coefficients(dt)
        u = alpha * self._u_prev + beta * (e + self._e_prev)
        self._u_prev, self._e_prev = u, e
        return np.array([u])
