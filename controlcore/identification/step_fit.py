"""Initialization from one velocity step: a PT2 with a first-order Pade delay,

``G(s) = K / (T^2 s^2 + 2 d T s + 1) * (1 - s t_d / 2) / (1 + s t_d / 2)``,

fitted to a recorded step response by minimizing a pseudo-Huber loss of the pointwise
difference plus a steep penalty ``10^(|p| - limit)`` on pole magnitudes beyond ``limit``
(Powell), then converted to the sorted modal form the identifying EKF starts from.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy import optimize, signal

from controlcore.identification.modal import ModalModel

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class StepFit:
    gain: float  # K
    time_constant: float  # T [s]
    damping: float  # d
    delay: float  # t_d [s]
    loss: float

    def transfer(self) -> tuple[Vector, Vector]:
        """Numerator and denominator of G(s), highest power first."""
        t, d, td = self.time_constant, self.damping, self.delay
        num = self.gain * np.array([-td / 2.0, 1.0])
        den = np.polymul([t * t, 2.0 * d * t, 1.0], [td / 2.0, 1.0]).astype(float)
        return num, den

    def step(self, times: Vector, amplitude: float = 1.0) -> Vector:
        num, den = self.transfer()
        _, y = signal.step((num, den), T=times)
        return amplitude * np.asarray(y)

    def modal(self) -> ModalModel:
        """The same transfer function in modal form (c fixed, b from the residues), poles
        sorted by real part, then by the size of the imaginary part."""
        num, den = self.transfer()
        residues, poles, _ = signal.residue(num, den)
        order = sorted(range(len(poles)), key=lambda i: (poles[i].real, abs(poles[i].imag)))
        pairs, reals, b_pairs, b_reals = [], [], [], []
        used = set()
        for i in order:
            if i in used:
                continue
            p, r = poles[i], residues[i]
            if abs(p.imag) > 1e-9:
                j = next(k for k in order if k not in used and k != i
                         and abs(poles[k] - p.conjugate()) < 1e-6 * max(1.0, abs(p)))  # fmt: skip
                used |= {i, j}
                sigma, omega = p.real, abs(p.imag)
                # r/(s - p) + conj(r)/(s - conj p) = (b1 (s - sigma) + b2 omega) / quadratic
                rr = r if p.imag > 0 else r.conjugate()
                b1 = 2.0 * rr.real
                b2 = -2.0 * rr.imag
                pairs.append((sigma, omega))
                b_pairs += [b1, b2]
            else:
                used.add(i)
                reals.append(p.real)
                b_reals.append(r.real)
        return ModalModel(tuple(pairs), tuple(reals), tuple(b_pairs + b_reals))


def fit_step(times: Vector, response: Vector, amplitude: float, *, huber: float = 0.05,
             pole_limit: float = 100.0) -> StepFit:  # fmt: skip
    """Fit the PT2 + Pade(1) model to ``response`` of a step of ``amplitude`` at t = 0."""
    y = np.asarray(response, dtype=float) / amplitude
    t = np.asarray(times, dtype=float)
    final = float(np.mean(y[-max(3, len(y) // 10) :]))

    def loss(z: Vector) -> float:
        k, log_t, d, log_td = z
        tc, td = math.exp(log_t), math.exp(log_td)
        fit = StepFit(k, tc, abs(d), td, 0.0)
        num, den = fit.transfer()
        try:
            _, model = signal.step((num, den), T=t)
        except (ValueError, np.linalg.LinAlgError):
            return 1e12
        r = np.asarray(model) - y
        value = float(np.sum(huber**2 * (np.sqrt(1.0 + (r / huber) ** 2) - 1.0)))
        for p in np.roots(den):
            if abs(p) > pole_limit:
                value += 10.0 ** min(abs(p) - pole_limit, 12.0)
        return value

    start = np.array(
        [final or 1.0, math.log(max(t[-1] / 20.0, 1e-3)), 0.5, math.log(max(t[1] - t[0], 1e-3) * 5)]
    )
    best = optimize.minimize(loss, start, method="Powell", options={"maxiter": 4000, "xtol": 1e-6})
    k, log_t, d, log_td = best.x
    return StepFit(float(k), math.exp(log_t), abs(float(d)), math.exp(log_td), float(best.fun))
