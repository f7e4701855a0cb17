"""When an identified model can be trusted: information in P, a windowed output error, and
the best model seen so far.

The output error is only a convergence signal while the covariance is not growing faster than
the parameters' process noise ``rho`` would make it: at standstill P grows (no information)
while the error falls, and a model "converged" there has learned nothing.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.identification.iekf import IdentifyingEKF
from controlcore.identification.modal import ModalModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class Convergence:
    trace: float  # trace of the parameter covariance
    frobenius: float  # its Frobenius norm
    error: float  # Bartlett-windowed mean absolute output error
    informative: bool  # the covariance grows slower than rho allows: the error counts
    best_error: float  # lowest counted windowed error so far
    best: ModalModel | None  # the model at that moment


class ConvergenceMonitor:
    """Feed it every prediction error; ``window`` samples of Bartlett (triangular) weights."""

    def __init__(self, ekf: IdentifyingEKF, window: int = 500) -> None:
        if window < 2:
            raise ValueError("the error window needs at least 2 samples")
        self.ekf = ekf
        self.errors: deque[float] = deque(maxlen=window)
        weights = np.bartlett(window + 2)[1:-1]  # no zero weights at the ends
        self.weights = weights / weights.sum()
        self._norm: float | None = None
        self._t: float | None = None
        self.best_error = float("inf")
        self.best: ModalModel | None = None

    def update(self, error: float, t: float) -> Convergence:
        self.errors.append(abs(error))
        p = self.ekf.P[self.ekf.n :, self.ekf.n :]
        frob = float(np.linalg.norm(p))
        growth = 0.0
        if self._norm is not None and self._t is not None and t > self._t:
            growth = (frob - self._norm) / (t - self._t)
        self._norm, self._t = frob, t
        # with no information P grows at about rho sqrt(n) per second (the process noise alone)
        informative = growth < 0.5 * self.ekf.settings.rho * np.sqrt(p.shape[0])
        full = len(self.errors) == self.errors.maxlen
        w = self.weights[-len(self.errors) :]
        windowed = float(np.dot(w / w.sum(), np.asarray(self.errors)))
        if informative and full and windowed < self.best_error:
            self.best_error = windowed
            self.best = self.ekf.model()
            self.ekf.remember_good()
        return Convergence(
            float(np.trace(p)), frob, windowed, informative, self.best_error, self.best
        )
