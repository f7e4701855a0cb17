"""The discrete ARF position controller (saturating dynamic output feedback) for one axis.

Per tick: ``u_c = C_K z + D_K y + N_K r``, ``u = clip(u_c, -u_max, u_max)``,
``z <- Phi z + Gam_B y + Gam_E u``; the output is the saturated velocity command u [m/s].

Signs and offsets: ``y`` is the measured position and ``r`` the target position [m], along the
same axis and in the same frame (for a feature given as an error e = r - y, pass
measurement = -e and reference = 0). The certificate of the synthesis holds for moves that
start at rest with z = 0, so the controller works relative to the position at the first update
after ``reset()`` (``y - y0``, ``r - y0``): a target equal to the start position commands
nothing. If the control period differs from the design period, the continuous controller is
discretized again at the actual period on construction.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.arf_matrices import DiscreteArf
from controlcore.synthesis.result import SynthesisResult

Vector = NDArray[np.float64]


class ArfController:
    """result: a SynthesisResult or its ``to_dict()``; control_period [s]: None for the design
    rate; u_max [m/s]: None for the design bound (a lower bound keeps the certificate)."""

    def __init__(
        self,
        result: SynthesisResult | dict[str, Any],
        *,
        control_period: float | None = None,
        u_max: float | None = None,
    ) -> None:
        res = result if isinstance(result, SynthesisResult) else SynthesisResult.from_dict(result)
        period = res.discrete.period if control_period is None else float(control_period)
        if not (math.isfinite(period) and period > 0.0):
            raise ValueError(f"control_period must be a positive time [s], got {control_period}")
        self.u_max = res.u_max if u_max is None else float(u_max)
        if not (math.isfinite(self.u_max) and self.u_max > 0.0):
            raise ValueError(f"u_max must be a positive speed [m/s], got {u_max}")
        same = math.isclose(period, res.discrete.period, rel_tol=1e-9)
        self.matrices: DiscreteArf = res.discrete if same else res.continuous.discretize(period)
        self.z = np.zeros(self.matrices.Phi.shape[0])
        self.origin: float | None = None

    @property
    def period(self) -> float:
        """The period [s] the controller is discretized for."""
        return self.matrices.period

    def reset(self) -> None:
        self.z[:] = 0.0
        self.origin = None

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        """measurement: position y (1,) [m]; reference: target r (1,) [m]; returns the velocity
        command (1,) [m/s]. ``dt`` is not used: the controller runs at its period."""
        y_abs = float(np.asarray(measurement, dtype=float).reshape(-1)[0])
        if self.origin is None:
            self.origin = y_abs
        y = y_abs - self.origin
        r = float(np.asarray(reference, dtype=float).reshape(-1)[0]) - self.origin
        m = self.matrices
        u_c = float(m.C_K[0] @ self.z) + float(m.D_K[0, 0]) * y + m.N_K * r
        u = min(max(u_c, -self.u_max), self.u_max)
        self.z = m.Phi @ self.z + m.Gam_B[:, 0] * y + m.Gam_E[:, 0] * u
        return np.full(np.shape(reference), u, dtype=float)
