"""When an identified model can be trusted: information in P, a windowed output error, and
the best model seen so far.

The output error is only a convergence signal while the covariance is not growing faster than
the parameters' process noise ``rho`` would make it: at standstill P grows (no information)
while the error falls, and a model "converged" there has learned nothing.
"""

from __future__ import annotations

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
    """Feed it every prediction error (:meth:`add`, cheap) and evaluate when a reading is
    wanted (:meth:`evaluate`, e.g. a few times a second); ``window`` samples of Bartlett
    (triangular) weights, largest in the middle of the window."""

    def __init__(self, ekf: IdentifyingEKF, window: int = 500) -> None:
        if window < 2:
            raise ValueError("the error window needs at least 2 samples")
        self.ekf = ekf
        self.window = window
        self._ring = np.zeros(window)
        self._count = 0
        weights = np.bartlett(window + 2)[1:-1]  # no zero weights at the ends
        self.weights = weights / weights.sum()
        self._norm: float | None = None
        self._t: float | None = None
        self.best_error = float("inf")
        self.best: ModalModel | None = None

    @property
    def full(self) -> bool:
        """The error window holds ``window`` samples."""
        return self._count >= self.window

    def add(self, error: float) -> None:
        self._ring[self._count % self.window] = abs(error)
        self._count += 1

    def update(self, error: float, t: float) -> Convergence:
        """:meth:`add` and :meth:`evaluate` in one."""
        self.add(error)
        return self.evaluate(t)

    def evaluate(self, t: float) -> Convergence:
        p = self.ekf.P[self.ekf.n :, self.ekf.n :]
        frob = float(np.linalg.norm(p))
        growth = 0.0
        if self._norm is not None and self._t is not None and t > self._t:
            growth = (frob - self._norm) / (t - self._t)
        self._norm, self._t = frob, t
        # with no information P grows at about rho sqrt(n) per second (the process noise alone)
        informative = bool(growth < 0.5 * self.ekf.settings.rho * np.sqrt(p.shape[0]))
        n = min(self._count, self.window)
        if n == 0:
            windowed = float("inf")
        else:
            errors = np.roll(self._ring, -self._count)[-n:] if self.full else self._ring[:n]
            w = self.weights[-n:]
            windowed = float(np.dot(w / w.sum(), errors))
        if informative and self.full and windowed < self.best_error:
            self.best_error = windowed
            self.best = self.ekf.model()
            self.ekf.remember_good()
        return Convergence(
            float(np.trace(p)), frob, windowed, informative, self.best_error, self.best
        )
