"""The reference identification scenario: a lightly damped PT2 with a 33 ms delay (as a
third-order Pade approximation), a fifth-order plant, excited by random setpoint steps and
identified with a third-order model (one pair, one real pole) from a deliberately poor start.
"""

from __future__ import annotations

import math
from collections.abc import Iterator

import numpy as np
from numpy.typing import NDArray
from scipy import signal

from controlcore.identification.modal import ModalModel

Vector = NDArray[np.float64]

GAIN, TIME_CONSTANT, DAMPING, DELAY = 1.0041837, 1.1233985, 0.0300641, 0.033
START = ModalModel(((-2.0, 3.0),), (-2.0,), (0.4, -0.3, 0.8))  # poles [s1, w1, s2] = [-2, 3, -2]


def true_pair() -> tuple[float, float]:
    """(s, w) of the PT2's poles [1/s]."""
    t, d = TIME_CONSTANT, DAMPING
    return -d / t, math.sqrt(1.0 - d * d) / t


def transfer() -> tuple[Vector, Vector]:
    """Numerator and denominator of the fifth-order plant, highest power first."""
    td = DELAY
    pade_num = [-(td**3) / 120.0, td**2 / 10.0, -td / 2.0, 1.0]
    pade_den = [td**3 / 120.0, td**2 / 10.0, td / 2.0, 1.0]
    t, d = TIME_CONSTANT, DAMPING
    den = np.polymul([t * t, 2.0 * d * t, 1.0], pade_den).astype(float)
    return GAIN * np.array(pade_num), den


def samples(
    rate_hz: float, seconds: float, noise: float = 0.0, seed: int = 1,
    steps_per_minute: float = 40.0,
) -> Iterator[tuple[float, float, float]]:  # fmt: skip
    """(t, u, y): random setpoint steps in [-1, 1] (about ``steps_per_minute``), the plant's
    output sampled at ``rate_hz`` with white noise of std ``noise``."""
    period = 1.0 / rate_hz
    a, b, c, d, _ = signal.cont2discrete(signal.tf2ss(*transfer()), period, method="zoh")
    b, c, dd = b[:, 0], c[0], float(d[0, 0])
    rng = np.random.default_rng(seed)
    mean_hold = 60.0 / steps_per_minute
    x, u, next_step = np.zeros(a.shape[0]), 0.0, 0.0
    for k in range(round(seconds * rate_hz)):
        t = k * period
        if t >= next_step:
            u, next_step = rng.uniform(-1.0, 1.0), t + rng.uniform(0.5, 1.5) * mean_hold
        yield t, u, float(c @ x) + dd * u + noise * rng.standard_normal()
        x = a @ x + b * u
