"""Linear models in modal form: complex pole pairs and real poles, one input, one output.

``A = blockdiag([[s_i, w_i], [-w_i, s_i]] ..., sigma_j ...)``, ``y = C x + d u`` with the output
fixed (``c = [1, 0]`` per pair, ``1`` per real pole) for identifiability, ``b`` free. The
discrete form over a sample time T (zero-order hold) is exact, block by block, with its
derivatives with respect to every parameter (for the filter's Jacobians).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray
from scipy import signal

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class ModalModel:
    pairs: tuple[tuple[float, float], ...]  # (s, w): poles s +- j w [1/s], w > 0
    reals: tuple[float, ...]  # real poles [1/s]
    b: tuple[float, ...]  # input vector, length 2 * pairs + reals
    d: float = 0.0  # feedthrough

    def __post_init__(self) -> None:
        if len(self.b) != self.order:
            raise ValueError(f"b has {len(self.b)} entries, the model has order {self.order}")

    @property
    def order(self) -> int:
        return 2 * len(self.pairs) + len(self.reals)

    @property
    def poles(self) -> list[complex]:
        out: list[complex] = []
        for s, w in self.pairs:
            out += [complex(s, w), complex(s, -w)]
        return out + [complex(r, 0.0) for r in self.reals]

    def matrices(self) -> tuple[Vector, Vector, Vector]:
        """Continuous A (n, n), B (n,), C (n,)."""
        n = self.order
        a, c = np.zeros((n, n)), np.zeros(n)
        k = 0
        for s, w in self.pairs:
            a[k : k + 2, k : k + 2] = [[s, w], [-w, s]]
            c[k] = 1.0
            k += 2
        for r in self.reals:
            a[k, k] = r
            c[k] = 1.0
            k += 1
        return a, np.asarray(self.b, dtype=float), c

    def simulate(self, u: Vector, period: float) -> Vector:
        """The output for the input sequence ``u`` held for ``period`` each (zero-order hold),
        from rest: y[k] before the k-th input acts, plus the feedthrough."""
        a, b, c = self.matrices()
        ad, bd, cd, dd, _ = signal.cont2discrete(
            (a, b[:, None], c[None, :], np.array([[self.d]])), period
        )
        num, den = signal.ss2tf(ad, bd, cd, dd)
        out: Vector = signal.lfilter(num[0], den, u)
        return out

    def dc_gain(self) -> float:
        a, b, c = self.matrices()
        return float(-c @ np.linalg.solve(a, b)) + self.d


@njit(cache=True)
def pair_step(
    s: float, w: float, b: Vector, T: float
) -> tuple[Vector, Vector, Vector, Vector, Vector, Vector]:
    """Exact ZOH step of one pair block: Phi (2, 2), Gamma-per-b (2, 2) (Gamma u = G b u), and the
    derivatives dPhi/ds, dPhi/dw, dG b/ds, dG b/dw (the last two as (2,) vectors for unit u)."""
    e, co, si = math.exp(s * T), math.cos(w * T), math.sin(w * T)
    phi = e * np.array([[co, si], [-si, co]])
    dphi_ds = T * phi
    dphi_dw = e * T * np.array([[-si, co], [-co, -si]])
    den = s * s + w * w
    a_inv = np.array([[s, -w], [w, s]]) / den
    g = a_inv @ (phi - np.eye(2))  # Gamma = g b
    gb = g @ b
    dgb_ds = a_inv @ (dphi_ds @ b) - a_inv @ gb
    dgb_dw = a_inv @ (dphi_dw @ b) - a_inv @ (np.array([[0.0, 1.0], [-1.0, 0.0]]) @ gb)
    return phi, g, dphi_ds, dphi_dw, dgb_ds, dgb_dw


@njit(cache=True)
def real_step(r: float, T: float) -> tuple[float, float, float, float]:
    """Exact ZOH step of a real pole: phi, gamma (per unit b), dphi/dr, dgamma/dr."""
    phi = math.exp(r * T)
    if abs(r * T) < 1e-9:
        return phi, T, T * phi, T * T / 2.0
    gamma = (phi - 1.0) / r
    return phi, gamma, T * phi, (T * phi * r - (phi - 1.0)) / (r * r)
