"""A task: the velocity-form constraint ``Psi qd = yd`` that one constraint hands the solver."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class Task:
    """Rows of the solver's equation system for one constraint.

    jacobian: Psi, shape (m, nv); rate: yd°, shape (m,), the controller output in the feature's
    units; weights: shape (m,), multiplies each row (makes m and rad comparable).
    """

    name: str
    jacobian: Vector
    rate: Vector
    weights: Vector

    def __post_init__(self) -> None:
        m = self.rate.shape[0]
        if self.jacobian.ndim != 2 or self.jacobian.shape[0] != m or self.weights.shape != (m,):
            raise ValueError(
                f"task {self.name}: jacobian {self.jacobian.shape}, rate {self.rate.shape}, "
                f"weights {self.weights.shape} do not agree"
            )

    @staticmethod
    def unweighted(name: str, jacobian: Vector, rate: Vector) -> Task:
        return Task(name, jacobian, rate, np.ones(rate.shape[0]))
