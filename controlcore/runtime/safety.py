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
        finite = np.isfinite(lower) & np.isfinite(upper)
        self._guarded = np.flatnonzero(finite)
        self._lower = lower[finite] + config.joint_margin
        self._upper = upper[finite] - config.joint_margin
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
        if not (np.all(np.isfinite(q)) and np.all(np.isfinite(contact))):
            return Fault(FaultKind.NON_FINITE, "the robot reported a non-finite value")
        force = math.sqrt(float(contact[:3] @ contact[:3]))
        if force > self.force_limit:
            return Fault(
                FaultKind.FORCE_LIMIT,
                f"contact force {force:.1f} N exceeds the limit {self.force_limit:.1f} N",
            )
        torque = math.sqrt(float(contact[3:] @ contact[3:]))
        if torque > self.torque_limit:
            return Fault(
                FaultKind.TORQUE_LIMIT,
                f"contact torque {torque:.2f} N m exceeds the limit {self.torque_limit:.2f} N m",
            )
        guarded = q[self._guarded]
        outside = np.flatnonzero((guarded < self._lower) | (guarded > self._upper))
        if outside.size:
            j = int(self._guarded[outside[0]])
            return Fault(
                FaultKind.JOINT_LIMIT,
                f"joint {self._joint_names[j]} at {q[j]:.3f} rad is at its limit",
            )
        if np.any(tcp < self.workspace_min) or np.any(tcp > self.workspace_max):
            return Fault(
                FaultKind.WORKSPACE,
                f"tool centre point {np.round(tcp, 3).tolist()} m left the workspace "
                f"{self.workspace_min.round(3).tolist()} .. {self.workspace_max.round(3).tolist()}",
            )
        return None
