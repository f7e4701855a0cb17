"""The board skills share with the programs' hosts, across threads: errors of identified
models with the thresholds that accept them, synthesized controllers by name, and requests
for a synthesis.

The self-tuning loop runs on it: an identification job publishes its model error; a
``model_error_below`` monitor compares it with the model's threshold; a ``synthesize`` skill
posts a request; the host synthesizes (in a worker process), publishes the controller under
the requested name, lowers the threshold by 25 % and raises the ``synthesized`` event; the next
move-to skill that names the controller loads it at entry.
"""

from __future__ import annotations

import math
import threading
from collections import deque
from dataclasses import dataclass
from typing import Any

LOWER_BY = 0.75  # the threshold after a successful re-parametrization, relative


@dataclass(frozen=True)
class ControllerRequest:
    """Posted by a ``synthesize`` skill at entry."""

    path: str  # the skill's node path
    model: str  # identified model to synthesize from
    controller: str  # name to publish the result under
    u_max: float  # speed limit [m/s]
    x0: tuple[float, float, float, float]  # initial-state box half widths [m, m/s, m/s^2, m/s^3]
    rho: float  # pole region: real parts >= -rho / 2 [1/s]
    theta_max: float  # largest imaginary part of the closed-loop poles [1/s]


class Board:
    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._errors: dict[str, float] = {}
        self._thresholds: dict[str, float] = {}
        self._controllers: dict[str, dict[str, Any]] = {}
        self._requests: deque[ControllerRequest] = deque(maxlen=100)

    # --- identified models -------------------------------------------------------------------
    def publish_model_error(self, model: str, error: float) -> None:
        with self._lock:
            self._errors[model] = error

    def model_error(self, model: str) -> float:
        """The latest error of ``model``; infinite before the first."""
        with self._lock:
            return self._errors.get(model, math.inf)

    def model_errors(self) -> dict[str, float]:
        with self._lock:
            return dict(self._errors)

    def threshold(self, model: str, initial: float) -> float:
        """The threshold ``model``'s error must go below: ``initial`` until it was lowered."""
        with self._lock:
            return self._thresholds.setdefault(model, initial)

    def lower_threshold(self, model: str, factor: float = LOWER_BY) -> float:
        """After a successful re-parametrization: a new synthesis needs a better model."""
        with self._lock:
            value = self._thresholds.get(model, math.inf) * factor
            self._thresholds[model] = value
            return value

    # --- synthesized controllers ---------------------------------------------------------------
    def publish_controller(self, name: str, parameters: dict[str, Any]) -> None:
        with self._lock:
            self._controllers[name] = parameters

    def controller(self, name: str) -> dict[str, Any] | None:
        with self._lock:
            return self._controllers.get(name)

    def controllers(self) -> list[str]:
        with self._lock:
            return sorted(self._controllers)

    # --- requests --------------------------------------------------------------------------------
    def request(self, request: ControllerRequest) -> None:
        with self._lock:
            self._requests.append(request)

    def take_requests(self) -> list[ControllerRequest]:
        """The requests posted since the last call, oldest first."""
        with self._lock:
            out = list(self._requests)
            self._requests.clear()
            return out
