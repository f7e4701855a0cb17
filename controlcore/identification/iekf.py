"""The identifying extended Kalman filter: a linear model's parameters in the filter's state.

The augmented state is ``z = [x; theta]`` with ``theta = [s_1, w_1, ..., r_1, ..., b, (d)]``;
parameters have no dynamics, their process noise ``rho`` lets them move. Propagation is exact
per sample (zero-order hold, block by block, see ``modal``), with analytic Jacobians; the
covariance update is in Joseph form. Timestamps come with the samples: a gap of more than
``max_gap`` nominal periods resets the model states and skips adaptation. A NaN or an exploding
covariance restores the last good model.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.identification.kernel import DIVERGED, ekf_step
from controlcore.identification.modal import ModalModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class IEKFSettings:
    rho: float = 0.5  # process noise of the estimated parameters (per second)
    measurement_noise: float = 1.0  # R
    initial_parameter_variance: float = 100.0
    initial_state_variance: float = 1.0
    max_gap: float = 10.0  # in nominal sample periods
    max_trace: float = 1e8  # divergence: trace(P) beyond this
    propagation: str = "exact"  # "exact" or "euler" (only to show the Euler bias)
    estimate_feedthrough: bool = True  # False: d stays at the initial model's value


class IdentifyingEKF:
    def __init__(
        self, initial: ModalModel, period: float, settings: IEKFSettings | None = None
    ) -> None:
        """initial: the model to start from (poles, b); period: nominal sample time [s]."""
        self.settings = settings or IEKFSettings()
        self.period = period
        self.n_pairs, self.n_reals = len(initial.pairs), len(initial.reals)
        self.n = initial.order
        self.theta = self._pack(initial)
        self.x = np.zeros(self.n)
        m = self.n + len(self.theta)
        self.P = np.zeros((m, m))
        self.P[: self.n, : self.n] = np.eye(self.n) * self.settings.initial_state_variance
        self.P[self.n :, self.n :] = (
            np.eye(len(self.theta)) * self.settings.initial_parameter_variance
        )
        if not self.settings.estimate_feedthrough:
            self.P[-1, -1] = 0.0
        self._last_t: float | None = None
        self._last_u = 0.0
        self._good = (self.theta.copy(), self.P.copy())
        self.resets = 0
        self.recoveries = 0
        self.last_error = 0.0

    # --- model <-> parameter vector ---------------------------------------------------------
    def _pack(self, model: ModalModel) -> Vector:
        poles = [v for pair in model.pairs for v in pair] + list(model.reals)
        return np.array(poles + list(model.b) + [model.d], dtype=float)

    def model(self) -> ModalModel:
        t = self.theta
        k = 2 * self.n_pairs
        pairs = tuple((float(t[2 * i]), abs(float(t[2 * i + 1]))) for i in range(self.n_pairs))
        reals = tuple(float(v) for v in t[k : k + self.n_reals])
        b = tuple(float(v) for v in t[k + self.n_reals : k + self.n_reals + self.n])
        return ModalModel(pairs, reals, b, float(t[-1]))

    # --- one sample ---------------------------------------------------------------------------
    def update(self, u: float, y: float, t: float) -> float:
        """Sample: input ``u`` applied since the last sample, output ``y`` at time ``t`` [s].
        Returns the output prediction error before the update."""
        if self._last_t is None or t - self._last_t > self.settings.max_gap * self.period:
            self.x[:] = 0.0  # a gap (or the start): the model's state is unknown
            self._last_t, self._last_u = t, u
            self.resets += 1
            return 0.0
        dt = t - self._last_t
        self._last_t = t
        s = self.settings
        innovation, status = ekf_step(
            self.x, self.theta, self.P, self._last_u, u, y, dt, self.n_pairs, self.n_reals,
            s.rho, s.measurement_noise, s.max_trace, s.propagation == "euler",
            s.estimate_feedthrough,
        )  # fmt: skip
        self._last_u = u
        if status == DIVERGED:
            self.theta, self.P = self._good[0].copy(), self._good[1].copy()
            self.x[:] = 0.0
            self.recoveries += 1
            return innovation
        self.last_error = innovation
        return innovation

    def remember_good(self) -> None:
        """Mark the current model as the one to recover to after a divergence."""
        self._good = (self.theta.copy(), self.P.copy())


def damping_ratio(s: float, w: float) -> float:
    return -s / math.hypot(s, w)
