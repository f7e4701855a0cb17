"""A task: the velocity-form constraint ``Psi qd = yd`` that one constraint hands the solver."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class Task(NamedTuple):
    """Rows of the solver's equation system for one constraint (built every tick).

    jacobian: Psi, shape (m, nv); rate: yd°, shape (m,), the controller output in the feature's
    units; weights: shape (m,), multiplies each row (makes m and rad comparable). The solver
    checks the shapes.
    """

    name: str
    jacobian: Vector
    rate: Vector
    weights: Vector

    @staticmethod
    def unweighted(name: str, jacobian: Vector, rate: Vector) -> Task:
        return Task(name, jacobian, rate, np.ones(rate.shape[0]))
