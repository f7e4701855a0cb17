"""The matrices of a saturating dynamic output-feedback (ARF) controller, continuous and discrete.

Continuous: ``z' = A_K z + B_K y + E_K sat(u_c)``, ``u_c = C_K z + D_K y + N_K r``, with the
auxiliary (analysis-only) output ``u_H = C_H z + D_H y``. Discrete at the period T (zero-order
hold on y and sat(u_c)): ``z[k+1] = Phi z[k] + Gam_B y[k] + Gam_E sat(u_c[k])``.
"""

from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.plant import PositionPlant, zoh

Matrix = NDArray[np.float64]

_CONTINUOUS = ("A_K", "B_K", "C_K", "D_K", "E_K", "C_H", "D_H")
_DISCRETE = ("Phi", "Gam_B", "Gam_E", "C_K", "D_K")


def _matrices(obj: object, names: tuple[str, ...]) -> dict[str, list[list[float]]]:
    return {k: np.asarray(getattr(obj, k)).tolist() for k in names}


@dataclass(frozen=True)
class ContinuousArf:
    A_K: Matrix  # (n, n)
    B_K: Matrix  # (n, 1)
    C_K: Matrix  # (1, n)
    D_K: Matrix  # (1, 1)
    E_K: Matrix  # (n, 1)
    C_H: Matrix  # (1, n)
    D_H: Matrix  # (1, 1)
    N_K: float = 0.0  # prefilter gain on the reference

    def closed_loop(self, plant: PositionPlant, delta: Matrix | None = None) -> Matrix:
        """Closed-loop matrix of ``[x; z]`` for r = 0 where the actuator is replaced by
        ``u = Delta u_c + (I - Delta) u_H`` (Delta = I, the default: unsaturated loop with E_K
        acting); shape (2n, 2n)."""
        d = np.eye(1) if delta is None else delta
        c_i = d @ self.C_K + (np.eye(1) - d) @ self.C_H
        d_i = d @ self.D_K + (np.eye(1) - d) @ self.D_H
        A, B, C = plant.A, plant.B, plant.C
        top = [A + B @ d_i @ C, B @ c_i]
        return np.block([top, [self.B_K @ C + self.E_K @ d_i @ C, self.A_K + self.E_K @ c_i]])

    def with_prefilter(self, plant: PositionPlant) -> ContinuousArf:
        """The same controller with ``N_K = (-[C, 0] A_cl^-1 B_V)^-1``, B_V = [B; E_K]: unit
        static gain from r to y."""
        a_cl = self.closed_loop(plant)
        b_v = np.vstack([plant.B, self.E_K])
        c_0 = np.hstack([plant.C, np.zeros((1, self.A_K.shape[0]))])
        gain = float(-(c_0 @ np.linalg.solve(a_cl, b_v))[0, 0])
        return replace(self, N_K=1.0 / gain)

    def discretize(self, period: float) -> DiscreteArf:
        """Zero-order-hold discretization at ``period`` [s]: the top block row of
        ``expm([[A_K, B_K, E_K], [0, 0, 0]] T)``."""
        phi, gam = zoh(self.A_K, np.hstack([self.B_K, self.E_K]), period)
        return DiscreteArf(phi, gam[:, :1], gam[:, 1:], self.C_K, self.D_K, self.N_K, period)

    def to_dict(self) -> dict[str, Any]:
        return {**_matrices(self, _CONTINUOUS), "N_K": self.N_K}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> ContinuousArf:
        m = {k: np.array(data[k], dtype=float) for k in _CONTINUOUS}
        return cls(**m, N_K=float(data["N_K"]))


@dataclass(frozen=True)
class DiscreteArf:
    Phi: Matrix  # (n, n)
    Gam_B: Matrix  # (n, 1)
    Gam_E: Matrix  # (n, 1)
    C_K: Matrix  # (1, n)
    D_K: Matrix  # (1, 1)
    N_K: float
    period: float  # T [s]

    def to_dict(self) -> dict[str, Any]:
        return {**_matrices(self, _DISCRETE), "N_K": self.N_K, "period": self.period}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> DiscreteArf:
        m = {k: np.array(data[k], dtype=float) for k in _DISCRETE}
        return cls(**m, N_K=float(data["N_K"]), period=float(data["period"]))
