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

from controlcore.identification.modal import ModalModel, pair_step, real_step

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
        f, F = self._propagate(self._last_u, dt)
        P = F @ self.P @ F.T
        q = self.settings.rho * dt
        P[self.n :, self.n :] += np.eye(len(self.theta)) * q
        self.x = f
        self._last_u = u
        h = np.zeros(self.n + len(self.theta))
        h[: self.n] = self._output_row()
        h[-1] = u  # dy/dd
        y_hat = float(h[: self.n] @ self.x) + self.theta[-1] * u
        innovation = y - y_hat
        s = float(h @ P @ h) + self.settings.measurement_noise
        k = P @ h / s
        z = np.concatenate([self.x, self.theta]) + k * innovation
        ikh = np.eye(len(z)) - np.outer(k, h)
        P = ikh @ P @ ikh.T + np.outer(k, k) * self.settings.measurement_noise  # Joseph form
        P = 0.5 * (P + P.T)
        if not np.all(np.isfinite(z)) or np.trace(P) > self.settings.max_trace:
            self.theta, self.P = self._good[0].copy(), self._good[1].copy()
            self.x[:] = 0.0
            self.recoveries += 1
            return innovation
        self.x, self.theta, self.P = z[: self.n], z[self.n :], P
        self.last_error = innovation
        return innovation

    def remember_good(self) -> None:
        """Mark the current model as the one to recover to after a divergence."""
        self._good = (self.theta.copy(), self.P.copy())

    def _output_row(self) -> Vector:
        c = np.zeros(self.n)
        c[0 : 2 * self.n_pairs : 2] = 1.0
        c[2 * self.n_pairs :] = 1.0
        return c

    def _propagate(self, u: float, T: float) -> tuple[Vector, Vector]:
        """Next state f and Jacobian F = d f / d z (z = [x; theta])."""
        n, t = self.n, self.theta
        m = n + len(t)
        F = np.eye(m)
        f = np.zeros(n)
        x = self.x
        b_at = 2 * self.n_pairs + self.n_reals  # where b starts in theta
        euler = self.settings.propagation == "euler"
        for i in range(self.n_pairs):
            s, w = t[2 * i], t[2 * i + 1]
            rows = slice(2 * i, 2 * i + 2)
            b = t[b_at + 2 * i : b_at + 2 * i + 2]
            if euler:
                phi = np.eye(2) + T * np.array([[s, w], [-w, s]])
                g = T * np.eye(2)
                dphi_ds, dphi_dw = T * np.eye(2), T * np.array([[0.0, 1.0], [-1.0, 0.0]])
                dgb_ds = dgb_dw = np.zeros(2)
            else:
                phi, g, dphi_ds, dphi_dw, dgb_ds, dgb_dw = pair_step(s, w, b, T)
            f[rows] = phi @ x[rows] + g @ b * u
            F[rows, rows] = phi
            F[rows, n + 2 * i] = dphi_ds @ x[rows] + dgb_ds * u
            F[rows, n + 2 * i + 1] = dphi_dw @ x[rows] + dgb_dw * u
            F[rows, n + b_at + 2 * i : n + b_at + 2 * i + 2] = g * u
        for j in range(self.n_reals):
            k = 2 * self.n_pairs + j
            r, b_k = float(t[k]), float(t[b_at + k])
            if euler:
                p_k, gamma, dphi, dgamma = 1.0 + r * T, T, T, 0.0
            else:
                p_k, gamma, dphi, dgamma = real_step(r, T)
            f[k] = p_k * x[k] + gamma * b_k * u
            F[k, k] = p_k
            F[k, n + k] = dphi * x[k] + dgamma * b_k * u
            F[k, n + b_at + k] = gamma * u
        return f, F


def damping_ratio(s: float, w: float) -> float:
    return -s / math.hypot(s, w)
