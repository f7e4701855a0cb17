"""The compiled step of the identifying EKF: exact (or Euler) propagation of the modal model
with its Jacobian, and the Joseph-form measurement update.

State layout: ``x`` (n,) model states; ``theta = [s_1, w_1, ..., r_1, ..., b (n), d]``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

from controlcore.identification.modal import pair_step, real_step
from controlcore.itasc._numba_types import Arr

OK, DIVERGED = 0, 1


@njit(cache=True)
def propagate(
    x: Arr, theta: Arr, u: float, T: float, n_pairs: int, n_reals: int, euler: bool
) -> tuple[Arr, Arr]:
    """Next model state f (n,) after holding ``u`` for ``T`` and F = d f / d [x; theta]."""
    n = x.shape[0]
    m = n + theta.shape[0]
    F = np.eye(m)
    f = np.zeros(n)
    b_at = 2 * n_pairs + n_reals  # where b starts in theta
    for i in range(n_pairs):
        s, w = theta[2 * i], theta[2 * i + 1]
        r0 = 2 * i
        b = theta[b_at + r0 : b_at + r0 + 2].copy()
        xi = x[r0 : r0 + 2].copy()
        if euler:
            phi = np.array([[1.0 + T * s, T * w], [-T * w, 1.0 + T * s]])
            g = T * np.eye(2)
            dphi_ds = T * np.eye(2)
            dphi_dw = T * np.array([[0.0, 1.0], [-1.0, 0.0]])
            dgb_ds = np.zeros(2)
            dgb_dw = np.zeros(2)
        else:
            phi, g, dphi_ds, dphi_dw, dgb_ds, dgb_dw = pair_step(s, w, b, T)
        f[r0 : r0 + 2] = phi @ xi + (g @ b) * u
        F[r0 : r0 + 2, r0 : r0 + 2] = phi
        F[r0 : r0 + 2, n + r0] = dphi_ds @ xi + dgb_ds * u
        F[r0 : r0 + 2, n + r0 + 1] = dphi_dw @ xi + dgb_dw * u
        F[r0 : r0 + 2, n + b_at + r0 : n + b_at + r0 + 2] = g * u
    for j in range(n_reals):
        k = 2 * n_pairs + j
        r, b_k = theta[k], theta[b_at + k]
        if euler:
            p_k, gamma, dphi, dgamma = 1.0 + r * T, T, T, 0.0
        else:
            p_k, gamma, dphi, dgamma = real_step(r, T)
        f[k] = p_k * x[k] + gamma * b_k * u
        F[k, k] = p_k
        F[k, n + k] = dphi * x[k] + dgamma * b_k * u
        F[k, n + b_at + k] = gamma * u
    return f, F


@njit(cache=True)
def ekf_step(
    x: Arr,
    theta: Arr,
    P: Arr,
    u_held: float,
    u: float,
    y: float,
    T: float,
    n_pairs: int,
    n_reals: int,
    rho: float,
    noise: float,
    max_trace: float,
    euler: bool,
    estimate_d: bool,
) -> tuple[float, int]:
    """One sample: propagate over ``T`` with the input held since the last sample, then
    correct with ``y`` measured now (``u`` is the input from now on, for the feedthrough).
    Updates x, theta, P in place unless the result diverges; returns (innovation, status).
    With ``estimate_d`` false the feedthrough keeps its value (its variance must be zero)."""
    n = x.shape[0]
    p = theta.shape[0]
    m = n + p
    f, F = propagate(x, theta, u_held, T, n_pairs, n_reals, euler)
    Pp = F @ P @ F.T
    for i in range(n, m if estimate_d else m - 1):
        Pp[i, i] += rho * T
    h = np.zeros(m)
    for i in range(n_pairs):
        h[2 * i] = 1.0
    for j in range(n_reals):
        h[2 * n_pairs + j] = 1.0
    h[m - 1] = u
    y_hat = theta[p - 1] * u
    for i in range(n):
        y_hat += h[i] * f[i]
    innovation = y - y_hat
    ph = Pp @ h
    s = h @ ph + noise
    k = ph / s
    z = np.empty(m)
    z[:n] = f
    z[n:] = theta
    z += k * innovation
    ikh = np.eye(m) - np.outer(k, h)
    Pn = ikh @ Pp @ ikh.T + np.outer(k, k) * noise  # Joseph form
    Pn = 0.5 * (Pn + Pn.T)
    trace = 0.0
    for i in range(m):
        trace += Pn[i, i]
    if not (np.all(np.isfinite(z)) and np.isfinite(trace)) or trace > max_trace:
        return innovation, DIVERGED
    x[:] = z[:n]
    theta[:] = z[n:]
    P[:, :] = Pn
    return innovation, OK


def warm_up() -> None:
    """Compile (or load from the cache) the kernels now, not at an identification's first
    sample."""
    x, theta, P = np.zeros(3), np.array([-1.0, 1.0, -1.0, 1.0, 1.0, 1.0, 0.0]), np.eye(10)
    ekf_step(x, theta, P, 0.0, 1.0, 0.0, 0.01, 1, 1, 0.1, 1.0, 1e8, False, True)
