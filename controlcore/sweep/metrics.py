"""How a force settles in its band: settle time, peak, re-exits, from a stream of samples.

The same measures serve the sweep (a push skill's measured force from its entry, the contact)
and the force benchmark (the plate's spring force from the contact).
"""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class BandMetrics:
    settle_time: float | None  # [s] from t = 0 (the contact) until the error stays inside
    # +-D (the last sample outside; 0 if none); None: outside at the last sample
    peak: float  # largest force [N]
    overshoot: float  # peak above the target, 0 if never above [N]
    violations: int  # exits of the band after the force first entered it
    samples: int


class BandTracker:
    """Feed ``update(t, force)`` in time order; ``metrics()`` at any time.

    target: the force [N]; band: the steady tolerance D [N] (inside: |force - target| <= D).
    Times count from the moment settling is measured from (the contact) [s].
    """

    def __init__(self, target: float, band: float) -> None:
        self.target = target
        self.band = band
        self.t0: float | None = None
        self.t_last = 0.0
        self.last_outside: float | None = None  # time of the last sample outside [s]
        self.outside = False  # at the last sample
        self.entered = False  # inside at least once
        self.violations = 0
        self.peak = -math.inf
        self.samples = 0

    def update(self, t: float, force: float) -> None:
        if self.t0 is None:
            self.t0 = t
        self.t_last = t
        self.samples += 1
        self.peak = max(self.peak, force)
        outside = abs(force - self.target) > self.band
        if outside:
            self.last_outside = t
            if self.entered and not self.outside:
                self.violations += 1
        else:
            self.entered = True
        self.outside = outside

    def inside_for(self) -> float:
        """How long the force has been inside the band up to the last sample [s]."""
        if self.t0 is None or self.outside:
            return 0.0
        since = self.t0 if self.last_outside is None else self.last_outside
        return self.t_last - since

    def metrics(self) -> BandMetrics:
        settle: float | None = None
        if self.t0 is not None and not self.outside:
            settle = 0.0 if self.last_outside is None else self.last_outside
        peak = self.peak if self.samples else math.nan
        return BandMetrics(
            settle_time=settle,
            peak=peak,
            overshoot=max(0.0, peak - self.target) if self.samples else math.nan,
            violations=self.violations,
            samples=self.samples,
        )
