"""Monitors: conditions on signals that fire a skill's named events.

Every monitor has a current value (shown in telemetry) and fires when the value crosses its
threshold: force and torque thresholds along a signed axis of a frame (the wrench the tool
exerts, after tool-gravity compensation, low-pass filtered and required for 20 ms, so sensor
noise does not fire them), a duration, a control error below
a threshold, an identified model's error below a threshold (published by an identification
job), an external event set through the API, and a fault when the contact force exceeds a
limit; position / orientation reached within a tolerance.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from controlcore.itasc.features.base import Feature
from controlcore.itasc.features.orientation import OrientationFeature, rpy_matrix
from controlcore.itasc.features.position import PositionFeature
from controlcore.itasc.features.wrench import ForceFeature, TorqueFeature
from controlcore.itasc.frames import FrameRegistry
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sensing.filters import LowPass
from controlcore.sim.cell import Measurement
from controlcore.skills.board import Board
from controlcore.skills.parameters import Axis

FORCE_FILTER_TIME = 0.03  # [s] time constant of the force/torque monitors' low-pass
FORCE_CONFIRM_TIME = 0.02  # [s] above the threshold before the event fires (any control rate)


class Monitor:
    """A checked monitor: ``update`` computes the value and returns whether it fires."""

    def __init__(
        self,
        name: str,
        event: str,
        signal: Callable[[MonitorInput], float],
        fires: Callable[[float], bool],
        features: tuple[Feature, ...] = (),
    ) -> None:
        self.name = name
        self.event = event
        self._signal = signal
        self._fires = fires
        self._features = features
        self.value = math.nan

    def enter(self, kin: RobotKinematics) -> None:
        """When the monitored skill is entered: capture entry frames."""
        for feature in self._features:
            feature.enter(kin)

    def update(self, inputs: MonitorInput) -> bool:
        self.value = self._signal(inputs)
        return self._fires(self.value)


class MonitorInput:
    """What monitors read in one tick."""

    __slots__ = ("board", "dt", "elapsed", "errors", "external", "kinematics", "measurement")

    def __init__(
        self,
        kinematics: RobotKinematics,
        measurement: Measurement,
        dt: float,
        elapsed: float,
        external: frozenset[str],
        errors: Mapping[str, Callable[[], float]],
        board: Board | None,
    ) -> None:
        self.kinematics = kinematics
        self.measurement = measurement
        self.dt = dt  # control period [s]
        self.elapsed = elapsed  # time since the monitored skill was entered [s]
        self.external = external  # external events raised since the skill was entered
        self.errors = errors  # control error of each child skill by name
        self.board = board  # published model errors and their thresholds


def build_monitor(
    kind: str, name: str, event: str, fields: Mapping[str, Any], frames: FrameRegistry, tool: str
) -> Monitor:
    """``fields``: checked values (axis as Axis, threshold/seconds as float, frame name)."""
    if kind in ("force_threshold", "torque_threshold"):
        axis: Axis = fields["axis"]
        frame = frames.resolve(fields.get("frame") or "world", tool)
        feature = (
            ForceFeature(tool, frame, ("f" + axis[0],))
            if kind == "force_threshold"
            else TorqueFeature(tool, frame, ("m" + axis[0][-1],))
        )
        sign, threshold = axis[1], float(fields["threshold"])
        smooth = LowPass(FORCE_FILTER_TIME)
        held = [0.0, 0.0]  # [time above the threshold, control period] [s]

        def along(i: MonitorInput) -> float:
            held[1] = i.dt
            return smooth(sign * float(feature.value(i.kinematics, i.measurement)[0]), i.dt)

        def above(v: float) -> bool:
            held[0] = held[0] + held[1] if v >= threshold else 0.0
            return held[0] >= FORCE_CONFIRM_TIME - 1e-9

        return Monitor(name, event, along, above, (feature,))
    if kind in ("position_reached", "orientation_reached"):
        frame = frames.resolve(fields.get("frame") or "world", tool)
        tolerance = float(fields["threshold"])
        if kind == "position_reached":
            position = PositionFeature(tool, frame)
            target = np.asarray(fields["position"])
            watched: Feature = position

            def distance(i: MonitorInput) -> float:
                d = position.value(i.kinematics, i.measurement) - target
                return math.sqrt(float(d @ d))
        else:
            orientation = OrientationFeature(tool, frame, rpy_matrix(*fields["rpy"]))
            watched = orientation

            def distance(i: MonitorInput) -> float:
                d = orientation.value(i.kinematics, i.measurement)
                return math.sqrt(float(d @ d))

        return Monitor(name, event, distance, lambda v: v <= tolerance, (watched,))
    if kind == "duration":
        seconds = float(fields["seconds"])
        return Monitor(name, event, lambda i: i.elapsed, lambda v: v >= seconds)
    if kind == "control_error":
        child, threshold = str(fields["constraint"]), float(fields["threshold"])
        return Monitor(name, event, lambda i: i.errors[child](), lambda v: v <= threshold)
    if kind == "model_error_below":  # the threshold may have been lowered since
        model, initial = str(fields["model"]), float(fields["threshold"])
        current = [initial]

        def model_error(i: MonitorInput) -> float:
            if i.board is None:
                return math.inf
            current[0] = i.board.threshold(model, initial)
            return i.board.model_error(model)

        return Monitor(name, event, model_error, lambda v: v <= current[0])
    if kind == "external":
        return Monitor(name, event, lambda i: float(event in i.external), lambda v: v > 0.5)
    if kind == "fault":
        limit = float(fields["threshold"])

        def force(i: MonitorInput) -> float:
            f = i.measurement.wrench[:3]
            return math.sqrt(float(f @ f))

        return Monitor(name, event, force, lambda v: v > limit)
    raise ValueError(f"unknown monitor kind {kind!r}")
