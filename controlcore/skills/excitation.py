"""Random velocity steps for identification: back and forth along one axis.

Steps come in pairs with the same speed and duration, first along the axis, then back, so the
tool returns to where it started (up to the servo's lag); speed and duration are drawn
uniformly from ``[speed / 3, speed]`` and ``[min_hold, max_hold]`` with a fixed seed, so a run
is repeatable.
"""

from __future__ import annotations

import numpy as np


class StepSchedule:
    def __init__(self, speed: float, min_hold: float, max_hold: float, seed: int) -> None:
        if not 0.0 < min_hold <= max_hold:
            raise ValueError(f"need 0 < min_hold <= max_hold, got {min_hold}, {max_hold}")
        self.speed, self.min_hold, self.max_hold = speed, min_hold, max_hold
        self.rng = np.random.default_rng(seed)
        self._until = 0.0  # end of the current step [s]
        self._value = 0.0
        self._pair: tuple[float, float] | None = None  # the step still to be mirrored

    def __call__(self, t: float) -> float:
        """Velocity [m/s or rad/s] at ``t`` seconds after the skill was entered."""
        while t >= self._until:
            if self._pair is None:
                v = self.rng.uniform(self.speed / 3.0, self.speed)
                hold = self.rng.uniform(self.min_hold, self.max_hold)
                self._pair = (v, hold)
                self._value = v
            else:
                v, hold = self._pair
                self._pair = None
                self._value = -v
            self._until += hold
        return self._value
