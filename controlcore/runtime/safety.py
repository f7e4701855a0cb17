"""The safety layer: checks every tick that may end a run with a fault, and the e-stop.

Checked each tick, in this order: e-stop, stale sensor data (the robot's report did not
advance for ``watchdog_cycles``), contact force and torque limits, joint limits, the Cartesian
workspace, and non-finite controller outputs. A fault ends the active run (status
``faulted``, its reason in the record) and the robot is commanded to stand still. Faults are
also kept as events (with time, kind, reason and run) for the stream and the records.
"""

from __future__ import annotations

import enum
import math
import threading
from collections import deque
from dataclasses import dataclass

import numpy as np
from numba import njit
from numpy.typing import NDArray

from controlcore.errors import ConfigurationError
from controlcore.robots.profile import RobotProfile

Vector = NDArray[np.float64]

MAX_EVENTS = 500  # fault events kept in memory


class FaultKind(enum.StrEnum):
    ESTOP = "estop"
    SENSOR_STALE = "sensor_stale"
    COMMAND_STALE = "command_stale"
    FORCE_LIMIT = "force_limit"
    TORQUE_LIMIT = "torque_limit"
    JOINT_LIMIT = "joint_limit"
    WORKSPACE = "workspace"
    NON_FINITE = "non_finite"


@dataclass(frozen=True)
class Fault:
    kind: FaultKind
    reason: str

    def __str__(self) -> str:
        return f"{self.kind.value}: {self.reason}"


@dataclass(frozen=True)
class SafetyConfig:
    """Limits of the safety layer; ``None`` derives a limit from the robot profile.

    force_limit: contact force magnitude that faults the run [N] (default 90 % of the
    sensor's range); torque_limit likewise [N m]; watchdog_cycles: control cycles without a
    new sensor report before the run faults; joint_margin: distance to a joint's hard limit
    that faults [rad]; workspace_min / workspace_max: box the tool centre point must stay in
    [m] (default: above the table top, inside 1.1 x the reach around the base).
    """

    force_limit: float | None = None
    torque_limit: float | None = None
    watchdog_cycles: int = 5
    joint_margin: float = 0.005
    workspace_min: tuple[float, float, float] | None = None
    workspace_max: tuple[float, float, float] | None = None

    def __post_init__(self) -> None:
        for name in ("force_limit", "torque_limit"):
            value = getattr(self, name)
            if value is not None and not (math.isfinite(value) and value > 0.0):
                raise ConfigurationError(f"safety.{name} must be a positive number, got {value}")
        if self.watchdog_cycles < 1:
            raise ConfigurationError(
                f"safety.watchdog_cycles must be >= 1, got {self.watchdog_cycles}"
            )
        if not (math.isfinite(self.joint_margin) and self.joint_margin >= 0.0):
            raise ConfigurationError(f"safety.joint_margin must be >= 0, got {self.joint_margin}")


@dataclass(frozen=True)
class SafetyEvent:
    t: float  # simulated time [s]
    kind: FaultKind
    reason: str
    run_id: str | None

    def as_dict(self) -> dict[str, object]:
        return {"t": self.t, "kind": self.kind.value, "reason": self.reason, "run": self.run_id}


class SafetyMonitor:
    """The per-tick checks (control thread) and the e-stop latch (any thread)."""

    def __init__(
        self,
        config: SafetyConfig,
        profile: RobotProfile,
        lower: Vector,
        upper: Vector,
        table_top: float,
        joint_names: list[str],
    ) -> None:
        self.config = config
        sensor = profile.ft_sensor
        self.force_limit = config.force_limit or 0.9 * sensor.range_force
        self.torque_limit = config.torque_limit or 0.9 * sensor.range_torque
        reach = 1.1 * profile.reach
        self.workspace_min = np.array(config.workspace_min or (-reach, -reach, table_top - 0.01))
        self.workspace_max = np.array(config.workspace_max or (reach, reach, reach))
        if np.any(self.workspace_min >= self.workspace_max):
            raise ConfigurationError(
                f"safety workspace is empty: min {self.workspace_min} >= max {self.workspace_max}"
            )
        # joints without finite limits (continuous joints) are not checked
        finite = np.isfinite(lower) & np.isfinite(upper)
        self._lower = np.where(finite, lower + config.joint_margin, -np.inf)
        self._upper = np.where(finite, upper - config.joint_margin, np.inf)
        self._joint_names = joint_names
        self._last_t = -math.inf
        self._stale = 0
        self._estop_lock = threading.Lock()
        self._estop_reason: str | None = None
        self._events: deque[SafetyEvent] = deque(maxlen=MAX_EVENTS)
        self._events_lock = threading.Lock()

    # --- e-stop (any thread) -------------------------------------------------------------------
    def engage(self, reason: str) -> None:
        with self._estop_lock:
            if self._estop_reason is None:
                self._estop_reason = reason

    def release(self) -> bool:
        """Release the latch; False if it was not engaged."""
        with self._estop_lock:
            engaged = self._estop_reason is not None
            self._estop_reason = None
            return engaged

    @property
    def estop_reason(self) -> str | None:
        with self._estop_lock:
            return self._estop_reason

    # --- events (any thread) -------------------------------------------------------------------
    def record(self, t: float, fault: Fault, run_id: str | None) -> SafetyEvent:
        event = SafetyEvent(t, fault.kind, fault.reason, run_id)
        with self._events_lock:
            self._events.append(event)
        return event

    def events(self, since: float = -math.inf) -> list[SafetyEvent]:
        with self._events_lock:
            return [e for e in self._events if e.t > since]

    # --- the tick's checks (control thread) ----------------------------------------------------
    def check(self, t: float, q: Vector, contact: Vector, tcp: Vector) -> Fault | None:
        """The measurement checks of one tick: ``t`` the report's sample time, ``q`` the
        measured joints, ``contact`` the compensated contact wrench, ``tcp`` the tool centre
        point position."""
        reason = self.estop_reason
        if reason is not None:
            return Fault(FaultKind.ESTOP, reason)
        if t > self._last_t:
            self._last_t, self._stale = t, 0
        else:
            self._stale += 1
            if self._stale >= self.config.watchdog_cycles:
                return Fault(
                    FaultKind.SENSOR_STALE,
                    f"no new sensor report for {self._stale} cycles (last at t={t:.3f} s)",
                )
        code, index, value = violation(
            q, contact, tcp, self._lower, self._upper, self.workspace_min, self.workspace_max,
            self.force_limit, self.torque_limit,
        )  # fmt: skip
        if code == _OK:
            return None
        if code == _NON_FINITE:
            return Fault(FaultKind.NON_FINITE, "the robot reported a non-finite value")
        if code == _FORCE:
            return Fault(
                FaultKind.FORCE_LIMIT,
                f"contact force {value:.1f} N exceeds the limit {self.force_limit:.1f} N",
            )
        if code == _TORQUE:
            return Fault(
                FaultKind.TORQUE_LIMIT,
                f"contact torque {value:.2f} N m exceeds the limit {self.torque_limit:.2f} N m",
            )
        if code == _JOINT:
            return Fault(
                FaultKind.JOINT_LIMIT,
                f"joint {self._joint_names[index]} at {value:.3f} rad is at its limit",
            )
        return Fault(
            FaultKind.WORKSPACE,
            f"tool centre point {np.round(tcp, 3).tolist()} m left the workspace "
            f"{self.workspace_min.round(3).tolist()} .. {self.workspace_max.round(3).tolist()}",
        )


_OK, _NON_FINITE, _FORCE, _TORQUE, _JOINT, _WORKSPACE = range(6)


@njit(cache=True)
def violation(
    q: Vector, contact: Vector, tcp: Vector, lower: Vector, upper: Vector, w_min: Vector,
    w_max: Vector, force_limit: float, torque_limit: float,
) -> tuple[int, int, float]:  # fmt: skip
    """The first limit the measurement violates: (code, joint index, value)."""
    for v in q:
        if not np.isfinite(v):
            return _NON_FINITE, 0, 0.0
    for v in contact:
        if not np.isfinite(v):
            return _NON_FINITE, 0, 0.0
    force = np.sqrt(contact[0] ** 2 + contact[1] ** 2 + contact[2] ** 2)
    if force > force_limit:
        return _FORCE, 0, force
    torque = np.sqrt(contact[3] ** 2 + contact[4] ** 2 + contact[5] ** 2)
    if torque > torque_limit:
        return _TORQUE, 0, torque
    for j in range(q.shape[0]):
        if q[j] < lower[j] or q[j] > upper[j]:
            return _JOINT, j, q[j]
    for i in range(3):
        if tcp[i] < w_min[i] or tcp[i] > w_max[i]:
            return _WORKSPACE, i, tcp[i]
    return _OK, 0, 0.0
