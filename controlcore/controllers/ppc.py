"""Prescribed-performance force control (PPC): model-free, with the four practical safeguards.

The force error ``e = f - f_d`` is kept inside a band that shrinks from ``p0`` to the steady
tolerance ``D`` (``p(t) = (p0 - D) exp(-l t) + D``). For ``e(0) >= 0`` the band is
``-D < e < p(t)``, for ``e(0) <= 0`` it is ``-p(t) < e < D``: the error cannot change sign by
more than D, so the contact is kept and the force overshoots by at most D. The relative band
position is transformed by a logit, ``eps = ln(r / (1 - r))``, and the commanded velocity
along the pressing direction is ``u = -a eps - b (df/dt -+ p'/2)`` (a positive u presses
harder).

Safeguards (each activation is recorded in ``activations`` with its values):
(i) the relative band position is clipped to ``[eta, 1 - eta]`` before the logit;
(ii) when the error leaves the band on the decaying side, the band is shifted in time so the
current error lies on it (a continuous, piecewise-differentiable effective band ``p_eff``);
(iii) such a violation during the transient raises ``a``; (iv) a violation of the steady
bound ``D`` (noise) lowers ``a``. The changes of ``a`` are small, repeated (exponential rates
per second, the same at every control rate), and bounded.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from numpy.typing import NDArray

from controlcore.sensing.filters import FilteredDerivative, LowPass

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class PPCParameters:
    # Gains in velocity units, so one set serves every control rate (the dissertation's
    # a = 0.0002 is a position increment per 125 Hz cycle; a loop gain of a / (p0 + D) times
    # the contact stiffness must stay well below 1 / latency).
    a: float = 0.001  # gain on the transformed error [m/s]
    b: float = 0.0  # gain on the force rate [m/s per N/s]; 0 (derivative-free) for noisy sensors
    steady: float = 3.0  # D, steady tolerance [N] (must cover the sensor noise)
    p0: float | None = None  # initial band half width [N]; None: 1.5 |e(0)| + D
    decay: float = 3.0  # l, band decay rate [1/s]
    eta: float = 0.02  # (i) the relative band position is kept in [eta, 1 - eta]
    a_min: float = 0.0002
    a_max: float = 0.05
    # (iii)/(iv): while violations last, a grows / shrinks exponentially at these rates, per
    # second rather than per tick, so the adaptation is the same at 125 Hz and at 1 kHz
    raise_rate: float = 6.0  # [1/s]
    lower_rate: float = 8.0  # [1/s]
    relax_rate: float = 1.0  # [1/s] a raised gain returns to ``a`` once the transient is over
    derivative_tau: float = 0.02  # [s] low-pass of the force-rate estimate
    force_tau: float = 0.02  # [s] low-pass of the force itself (sensor noise)

    def __post_init__(self) -> None:
        for name in ("a", "steady", "decay", "a_min", "a_max", "derivative_tau"):
            if not getattr(self, name) > 0.0 and name != "derivative_tau":
                raise ValueError(f"PPC parameter {name} must be > 0, got {getattr(self, name)}")
        if self.b < 0.0 or not 0.0 < self.eta < 0.5:
            raise ValueError(f"PPC needs b >= 0 and 0 < eta < 0.5, got b={self.b}, eta={self.eta}")
        if not self.a_min <= self.a <= self.a_max:
            raise ValueError(
                f"PPC needs a_min <= a <= a_max, got {self.a_min}, {self.a}, {self.a_max}"
            )


@dataclass(frozen=True)
class Activation:
    t: float  # time since the controller started [s]
    safeguard: str  # "saturation", "time_shift", "raise_a", "lower_a"
    error: float  # e [N]
    bound: float  # the bound that was violated or reached [N]
    a: float  # gain after the activation


@dataclass
class BandState:
    """The band as the controller sees it now (for telemetry and plots)."""

    t: float = 0.0
    sign: float = 1.0  # +1: e(0) >= 0 (upper bound decays), -1: e(0) < 0
    p0: float = 0.0
    shift: float = 0.0  # time shift of the effective band [s]
    error: float = 0.0
    p_eff: float = 0.0
    a: float = 0.0
    activations: list[Activation] = field(default_factory=list)


def relative_position(mirrored_error: float, p: float, steady: float) -> float:
    """Where the mirrored error lies in the band ``(-D, p)``: 0 at -D, 1 at p."""
    return (mirrored_error + steady) / (p + steady)


def transform(e: float, p: float, steady: float, sign: float) -> float:
    """``eps`` of SPEC section 5: ``ln((D + e)/(p - e))`` for ``sign = +1`` (e(0) >= 0),
    ``ln((p + e)/(D - e))`` for ``sign = -1``; finite only strictly inside the band."""
    r = relative_position(sign * e, p, steady)
    return sign * math.log(r / (1.0 - r))


def inverse_transform(eps: float, p: float, steady: float, sign: float) -> float:
    """The error whose transform is ``eps`` (inside the band for every finite eps)."""
    r = 1.0 / (1.0 + math.exp(-sign * eps))
    return sign * (r * (p + steady) - steady)


class PPCController:
    """update(measurement=[f], reference=[f_d], dt) -> [u]: one force axis, sizes (1,)."""

    def __init__(self, params: PPCParameters | None = None) -> None:
        self.params = params or PPCParameters()
        self.rate = FilteredDerivative(self.params.derivative_tau)
        self.smooth = LowPass(self.params.force_tau)
        self.state = BandState()
        self._started = False

    def reset(self) -> None:
        self.rate.reset()
        self.smooth.reset()
        self.state = BandState()
        self._started = False

    @property
    def activations(self) -> list[Activation]:
        return self.state.activations

    def summary(self) -> dict[str, float | int]:
        """The band now and how often each safeguard acted (for telemetry and plots):
        error and p_eff in the pressing direction's force [N]."""
        s, p = self.state, self.params
        counts: dict[str, int] = {}
        for a in s.activations:
            counts[a.safeguard] = counts.get(a.safeguard, 0) + 1
        return {"t": s.t, "error": s.error, "upper": s.p_eff if s.sign > 0 else p.steady,
                "lower": -p.steady if s.sign > 0 else -s.p_eff, "steady": p.steady, "a": s.a,
                **{f"n_{k}": v for k, v in sorted(counts.items())}}  # fmt: skip

    def band(self, t: float) -> tuple[float, float]:
        """p_eff and its time derivative at controller time ``t`` [s]."""
        s, p = self.state, self.params
        decay = math.exp(-p.decay * (t - s.shift))
        return (s.p0 - p.steady) * decay + p.steady, -p.decay * (s.p0 - p.steady) * decay

    def transient_time(self) -> float:
        """When the original band has decayed to within 5 % of D [s]: violations before are
        the transient's, violations after are noise."""
        s, p = self.state, self.params
        return math.log((s.p0 - p.steady) / (0.05 * p.steady)) / p.decay

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        p, s = self.params, self.state
        f, fd = self.smooth(float(measurement[0]), dt), float(reference[0])
        e = f - fd
        if not self._started:
            self._started = True
            s.sign = 1.0 if e >= 0.0 else -1.0
            s.p0 = p.p0 if p.p0 is not None else 1.5 * abs(e) + p.steady
            s.p0 = max(s.p0, abs(e) + 1e-6, p.steady * 1.001)
            s.a = p.a
        else:
            s.t += dt
        t = s.t
        df = self.rate(f, dt)
        se = s.sign * e  # the error mirrored so that the decaying bound is on top
        p_eff, dp = self.band(t)
        if se >= p_eff:  # (ii) on or above the decaying bound: move the band so e lies on it
            # the transient is the original band's decay; later violations are noise
            transient = t < self.transient_time()
            s.shift = t + math.log(max(se - p.steady, 1e-12) / (s.p0 - p.steady)) / p.decay
            p_eff, dp = self.band(t)
            self._record("time_shift", e, s.sign * p_eff)
            if transient:  # (iii) a violation during the transient: more gain
                s.a = min(s.a * math.exp(p.raise_rate * dt), p.a_max)
                self._record("raise_a", e, s.sign * p_eff)
            else:  # (iv) in the steady band: noise, less gain
                s.a = max(s.a * math.exp(-p.lower_rate * dt), p.a_min)
                self._record("lower_a", e, s.sign * p_eff)
        elif se <= -p.steady:  # (iv) through the steady bound: noise, less gain
            s.a = max(s.a * math.exp(-p.lower_rate * dt), p.a_min)
            self._record("lower_a", e, -s.sign * p.steady)
        elif t >= self.transient_time() and s.a > p.a:
            # settled: let a gain raised in the transient relax back to the nominal a, so it
            # does not keep amplifying sensor noise
            s.a = max(s.a * math.exp(-p.relax_rate * dt), p.a)
        r = relative_position(se, p_eff, p.steady)
        if not p.eta <= r <= 1.0 - p.eta:  # (i) keep the logit finite
            r = min(max(r, p.eta), 1.0 - p.eta)
            self._record("saturation", e, s.sign * (p_eff if se > 0 else -p.steady))
        eps = math.log(r / (1.0 - r))
        # mirrored: u = -sign * a * eps - b (df/dt - sign p'/2)
        u = -s.sign * s.a * eps - p.b * (df - s.sign * dp / 2.0)
        s.error, s.p_eff = e, p_eff
        return np.array([u])

    def _record(self, safeguard: str, error: float, bound: float) -> None:
        s = self.state
        if len(s.activations) < 10000:
            s.activations.append(Activation(s.t, safeguard, error, bound, s.a))
