"""The native position-control baseline: a trapezoidal velocity profile, as robot controllers
plan point-to-point moves internally.

From the position at the first update after ``reset()`` (or after the reference changed) to the
reference: constant acceleration ``a_max`` up to ``v_max``, cruise, constant deceleration to the
target; a triangular profile when the distance is too short to reach ``v_max``. The output at
each tick is the profile's velocity plus ``gain`` times the difference between the profile's
position and the measurement (a small correction, 0 to disable), so the move ends on target
even when the robot lags the profile. A new reference plans a new move from rest at the
current measurement.
"""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class TrapezoidProfile:
    """Rest-to-rest profile over ``distance`` [m] (signed) with v_max [m/s], a_max [m/s^2]."""

    def __init__(self, distance: float, v_max: float, a_max: float) -> None:
        self.sign = 1.0 if distance >= 0.0 else -1.0
        self.distance = abs(distance)
        self.a_max = a_max
        # triangular if the distance does not allow reaching v_max
        self.v_peak = min(v_max, math.sqrt(self.distance * a_max))
        self.t_accel = self.v_peak / a_max
        cruise = self.distance - self.v_peak * self.t_accel
        self.t_cruise = cruise / self.v_peak if self.v_peak > 0.0 else 0.0
        self.duration = 2.0 * self.t_accel + self.t_cruise

    @property
    def triangular(self) -> bool:
        return self.t_cruise <= 1e-12

    def sample(self, t: float) -> tuple[float, float]:
        """Position (from the start) [m] and velocity [m/s] at time t [s]."""
        a, ta, tc = self.a_max, self.t_accel, self.t_cruise
        if t <= 0.0:
            return 0.0, 0.0
        if t < ta:
            return self.sign * 0.5 * a * t * t, self.sign * a * t
        if t < ta + tc:
            return self.sign * (0.5 * a * ta * ta + self.v_peak * (t - ta)), self.sign * self.v_peak
        if t < self.duration:
            rest = self.duration - t
            return self.sign * (self.distance - 0.5 * a * rest * rest), self.sign * a * rest
        return self.sign * self.distance, 0.0


class TrapezoidController:
    """v_max [m/s], a_max [m/s^2] > 0; gain [1/s] >= 0 on the profile position error."""

    def __init__(self, v_max: float, a_max: float, gain: float = 5.0) -> None:
        for name, value in (("v_max", v_max), ("a_max", a_max)):
            if not (math.isfinite(value) and value > 0.0):
                raise ValueError(f"{name} must be a positive number, got {value}")
        if not (math.isfinite(gain) and gain >= 0.0):
            raise ValueError(f"gain must be >= 0 [1/s], got {gain}")
        self.v_max, self.a_max, self.gain = float(v_max), float(a_max), float(gain)
        self.profile: TrapezoidProfile | None = None
        self.start = 0.0
        self.target = 0.0
        self.t = 0.0

    def reset(self) -> None:
        self.profile = None

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        """measurement: position (1,) [m]; reference: target (1,) [m]; dt: control period [s];
        returns the velocity command (1,) [m/s], within +- v_max."""
        y = float(np.asarray(measurement, dtype=float).reshape(-1)[0])
        r = float(np.asarray(reference, dtype=float).reshape(-1)[0])
        if self.profile is None or r != self.target:
            self.profile = TrapezoidProfile(r - y, self.v_max, self.a_max)
            self.start, self.target, self.t = y, r, 0.0
        p, v = self.profile.sample(self.t)
        self.t += dt
        u = v + self.gain * (self.start + p - y)
        u = min(max(u, -self.v_max), self.v_max)
        return np.full(np.shape(reference), u, dtype=float)
