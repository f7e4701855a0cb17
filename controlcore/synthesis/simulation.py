"""Closed-loop step responses of a position controller on a linear plant, sampled with a
zero-order hold at the control rate and optional input delay (whole ticks)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.controllers.base import Controller
from controlcore.synthesis.plant import PositionPlant, zoh

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class StepResponse:
    times: Vector  # (k,) [s]
    position: Vector  # (k,) [m], measured at each tick
    command: Vector  # (k,) [m/s], the controller's output at each tick
    target: float  # [m]
    start: float  # [m]

    def settle_time(self, band: float = 0.02) -> float:
        """First time after which the position stays within ``band`` times the step size of
        the target [s]; infinity if it never does."""
        err = np.abs(self.position - self.target)
        tol = band * abs(self.target - self.start)
        outside = np.nonzero(err > tol)[0]
        if len(outside) == 0:
            return 0.0
        last = int(outside[-1])
        return float(self.times[last + 1]) if last + 1 < len(self.times) else float("inf")

    def overshoot(self) -> float:
        """Largest excursion beyond the target, relative to the step size (>= 0)."""
        direction = np.sign(self.target - self.start)
        beyond = direction * (self.position - self.target)
        return max(0.0, float(np.max(beyond)) / abs(self.target - self.start))


def simulate_step(
    plant: PositionPlant,
    controller: Controller,
    target: float,
    duration: float,
    period: float,
    *,
    start: float = 0.0,
    input_delay: int = 0,
) -> StepResponse:
    """Run ``controller`` from rest at ``start`` [m] to ``target`` [m] for ``duration`` [s]
    at ``period`` [s]; the command reaches the plant ``input_delay`` ticks later."""
    a_d, b_cols = zoh(plant.A, plant.B, period)
    b_d = b_cols[:, 0]
    x = np.zeros(plant.order)
    x[0] = start
    controller.reset()
    pending = [0.0] * input_delay
    steps = round(duration / period)
    pos, cmd = np.zeros(steps), np.zeros(steps)
    ref = np.array([target])
    for k in range(steps):
        y = float(plant.C[0] @ x)
        u = float(controller.update(np.array([y]), ref, period)[0])
        pos[k], cmd[k] = y, u
        pending.append(u)
        x = a_d @ x + b_d * pending.pop(0)
    times = np.arange(steps, dtype=float) * period
    return StepResponse(times, pos, cmd, target, start)
