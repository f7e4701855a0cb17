"""State, input and output scaling for well-conditioned LMIs.

The initial-state box X0 is given in physical coordinates of the free response (position,
velocity, acceleration, jerk ...: one half-width per plant state, the rows of the observability
matrix). The design coordinates are ``x_s = T x`` with ``T = diag(s)^-1 O``. The scales are
``s_0 = box_0`` and ``s_k = max(box_k, u_max r^(k-1))`` for the derivatives, r the fastest plant
pole: X0 maps onto the unit box where it is at least as wide as the plant's own scale for that
derivative, inside it otherwise (a jerk box far narrower than the plant's natural jerk would
otherwise stretch the certified ellipsoid along that axis by orders of magnitude and leave the
LMIs ill-conditioned: Clarabel then only reaches reduced accuracy). The input is scaled by
u_max (``u_s = u / u_max``, the bound becomes 1) and the output
by the position half-width (``y_s = y / box[0]``). The controller's internal state needs no
mapping; only its input and output gains are scaled back.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from controlcore.errors import SynthesisInputError
from controlcore.synthesis.arf_matrices import ContinuousArf
from controlcore.synthesis.plant import PositionPlant

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class DesignScaling:
    T: Matrix  # (n, n), x_s = T x
    box: Matrix  # (n,), the half-widths of X0 in design coordinates (<= 1)
    u_scale: float  # u = u_scale u_s [m/s]
    y_scale: float  # y = y_scale y_s [m]

    @classmethod
    def from_box(
        cls, plant: PositionPlant, x0_box: tuple[float, ...], u_max: float
    ) -> DesignScaling:
        n = plant.order
        if len(x0_box) != n:
            raise SynthesisInputError(
                "x0_box", f"needs one half-width per plant state ({n}: position, velocity, "
                f"acceleration, jerk ...), got {len(x0_box)}"
            )  # fmt: skip
        for i, h in enumerate(x0_box):
            if not (math.isfinite(h) and h > 0.0):
                raise SynthesisInputError(f"x0_box[{i}]", f"must be a positive number, got {h}")
        if not (math.isfinite(u_max) and u_max > 0.0):
            raise SynthesisInputError("u_max", f"must be a positive speed [m/s], got {u_max}")
        obs = plant.observability()
        if np.linalg.cond(obs) > 1e12:
            raise SynthesisInputError("model", "the plant is not observable from the position")
        box = np.asarray(x0_box, dtype=float)
        r = max(float(np.max(np.abs(np.linalg.eigvals(plant.A)))), 1e-9)
        scales = np.maximum(box, u_max * r ** np.arange(-1.0, n - 1.0))
        scales[0] = box[0]
        return cls(np.diag(1.0 / scales) @ obs, box / scales, u_max, float(box[0]))

    def scale_plant(self, plant: PositionPlant) -> PositionPlant:
        t_inv = np.linalg.inv(self.T)
        b_s = self.T @ plant.B * self.u_scale
        return PositionPlant(self.T @ plant.A @ t_inv, b_s, plant.C @ t_inv / self.y_scale)

    def unscale_controller(self, k: ContinuousArf) -> ContinuousArf:
        """From scaled signals (y_s -> u_s) to physical ones (y [m] -> u [m/s])."""
        u, y = self.u_scale, self.y_scale
        return replace(
            k, B_K=k.B_K / y, C_K=k.C_K * u, D_K=k.D_K * u / y, E_K=k.E_K / u, C_H=k.C_H * u,
            D_H=k.D_H * u / y, N_K=k.N_K * u / y,
        )  # fmt: skip
