"""Small discrete filters for F/T signals: a first-order low-pass and a filtered derivative."""

from __future__ import annotations


class LowPass:
    """First-order low-pass ``y += (x - y) dt / (tau + dt)``, starting at the first sample.

    tau: time constant [s] (0 passes the signal through).
    """

    def __init__(self, tau: float) -> None:
        if tau < 0.0:
            raise ValueError(f"tau must be >= 0, got {tau}")
        self.tau = tau
        self.y: float | None = None

    def reset(self) -> None:
        self.y = None

    def __call__(self, x: float, dt: float) -> float:
        self.y = x if self.y is None else self.y + (x - self.y) * dt / (self.tau + dt)
        return self.y


class FilteredDerivative:
    """Derivative of the low-passed signal, ``d/dt LP(x)``: the low-pass keeps sensor noise
    from being amplified by 1/dt (a first-order "dirty derivative"). 0 on the first sample."""

    def __init__(self, tau: float) -> None:
        self.low_pass = LowPass(tau)
        self.previous: float | None = None

    def reset(self) -> None:
        self.low_pass.reset()
        self.previous = None

    def __call__(self, x: float, dt: float) -> float:
        y = self.low_pass(x, dt)
        rate = 0.0 if self.previous is None else (y - self.previous) / dt
        self.previous = y
        return rate
