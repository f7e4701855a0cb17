"""The design plant of one Cartesian position axis: a velocity model plus an output integrator.

For a velocity model ``v = ct xt + dt u``, ``xt' = At xt + bt u`` (commanded velocity ``u`` ->
measured velocity ``v``) the position plant is

    A = [[0, ct], [0, At]],  B = [dt; bt],  C = [1, 0, ..., 0]

with the state ``x = [position; xt]`` and the measured position ``y = C x``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import expm

from controlcore.errors import SynthesisInputError
from controlcore.identification.modal import ModalModel

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class PositionPlant:
    """Continuous single-input single-output plant ``x' = A x + B u``, ``y = C x``."""

    A: Matrix  # shape (n, n)
    B: Matrix  # shape (n, 1)
    C: Matrix  # shape (1, n)

    def __post_init__(self) -> None:
        n = self.A.shape[0]
        if self.A.shape != (n, n) or self.B.shape != (n, 1) or self.C.shape != (1, n):
            raise SynthesisInputError(
                "model", f"plant shapes A {self.A.shape}, B {self.B.shape}, C {self.C.shape} "
                f"do not fit one input, one output and {n} states"
            )  # fmt: skip
        if not (np.all(np.isfinite(self.A)) and np.all(np.isfinite(self.B))):
            raise SynthesisInputError("model", "the plant matrices contain NaN or infinity")

    @property
    def order(self) -> int:
        return int(self.A.shape[0])

    def observability(self) -> Matrix:
        """``[C; C A; ...; C A^(n-1)]``: maps the state to position and its n-1 derivatives
        (velocity, acceleration, jerk ...) of the free response; shape (n, n)."""
        rows = [self.C[0]]
        for _ in range(self.order - 1):
            rows.append(rows[-1] @ self.A)
        return np.array(rows)

    def to_dict(self) -> dict[str, list[list[float]]]:
        return {"A": self.A.tolist(), "B": self.B.tolist(), "C": self.C.tolist()}

    @classmethod
    def from_dict(cls, data: dict[str, list[list[float]]]) -> PositionPlant:
        return cls(*(np.array(data[k], dtype=float) for k in ("A", "B", "C")))


def integrate_velocity_model(
    a_t: Matrix, b_t: Matrix, c_t: Matrix, d_t: float = 0.0
) -> PositionPlant:
    """Augment a velocity model (At (m, m), bt (m,), ct (m,), feedthrough dt) by the position
    integrator; the result has m + 1 states, the position first."""
    a_t = np.atleast_2d(np.asarray(a_t, dtype=float))
    m = a_t.shape[0]
    b_t = np.asarray(b_t, dtype=float).reshape(m)
    c_t = np.asarray(c_t, dtype=float).reshape(m)
    A = np.zeros((m + 1, m + 1))
    A[0, 1:] = c_t
    A[1:, 1:] = a_t
    B = np.concatenate([[d_t], b_t]).reshape(m + 1, 1)
    C = np.zeros((1, m + 1))
    C[0, 0] = 1.0
    return PositionPlant(A, B, C)


def plant_from_modal(model: ModalModel) -> PositionPlant:
    """The position plant of an identified modal velocity model."""
    a, b, c = model.matrices()
    return integrate_velocity_model(a, b, c, model.d)


def zoh(a: Matrix, b: Matrix, period: float) -> tuple[Matrix, Matrix]:
    """Zero-order-hold discretization of ``x' = a x + b u`` at ``period`` [s]: ``(a_d, b_d)``,
    the top block row of ``expm([[a, b], [0, 0]] T)``; b (n, m) -> b_d (n, m)."""
    n, m = b.shape
    big = np.zeros((n + m, n + m))
    big[:n, :n], big[:n, n:] = a, b
    top = expm(big * period)[:n]
    return top[:, :n], top[:, n:]
