"""The elementary skills: each turns its parameter values into one constraint.

Axes are signed (``-z``): a move along ``-z`` at 0.02 m/s is a velocity constraint on ``vz``
with reference -0.02; a push along ``-z`` with 10 N is a force constraint on ``fz`` with
reference -10 N (the force the tool exerts, see ``features.wrench``). Move to skills complete
when their target is reached within the tolerance.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping
from typing import Any

import numpy as np

from controlcore.controllers.arf import ArfController
from controlcore.controllers.base import Controller
from controlcore.controllers.feedforward import FeedforwardController
from controlcore.controllers.impedance import ImpedanceController
from controlcore.controllers.line import StraightLineController
from controlcore.controllers.ppc import PPCController, PPCParameters
from controlcore.controllers.proportional import ProportionalController
from controlcore.controllers.signed import PressingDirection
from controlcore.controllers.trapezoid import TrapezoidController
from controlcore.itasc.constraint import Constraint
from controlcore.itasc.features.base import Feature
from controlcore.itasc.features.orientation import OrientationFeature, rpy_matrix
from controlcore.itasc.features.pose import PoseFeature
from controlcore.itasc.features.velocity import AngularVelocityFeature, LinearVelocityFeature
from controlcore.itasc.features.wrench import ForceFeature, TorqueFeature
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.task import Task
from controlcore.skills.board import Board, ControllerRequest
from controlcore.skills.excitation import StepSchedule
from controlcore.skills.parameters import LINEAR_AXES, ROTATION_AXES, Axis

_INDEX = {name: i for i, name in enumerate(LINEAR_AXES)} | {
    name: i for i, name in enumerate(ROTATION_AXES)
}


class ElementarySkill:
    """One constraint plus what the executor needs: completion and a rate limit."""

    def __init__(
        self,
        constraint: Constraint,
        max_rate: float = math.inf,
        tolerance: float | None = None,
        error_rows: slice = slice(None),
        schedule: Callable[[float], float] | None = None,
    ) -> None:
        self.constraint = constraint
        self.schedule = schedule  # reference as a function of the time since entry
        self.max_rate = max_rate  # |rate| cap of the constraint's task [m/s or rad/s]
        self.tolerance = tolerance  # completes when |error| <= tolerance (move to only)
        self.error_rows = error_rows  # the rows the error and tolerance are about

    def task(self, task: Task) -> Task:
        """The constraint's task with its rate capped at ``max_rate`` (direction kept)."""
        norm = math.sqrt(float(task.rate @ task.rate))
        if norm <= self.max_rate:
            return task
        return task._replace(rate=task.rate * (self.max_rate / norm))

    def error(self) -> float:
        e = self.constraint.error()[self.error_rows]
        return math.sqrt(float(e @ e))

    def reached(self) -> bool:
        return self.tolerance is not None and self.error() <= self.tolerance


def synthesis_request(path: str, values: Mapping[str, Any]) -> ControllerRequest:
    x0 = tuple(float(values[k]) for k in ("x0_position", "x0_velocity", "x0_acceleration",
                                          "x0_jerk"))  # fmt: skip
    return ControllerRequest(
        path, str(values["model"]), str(values["controller"]), float(values["u_max"]),
        (x0[0], x0[1], x0[2], x0[3]), float(values["rho"]), float(values["theta_max"]),
    )  # fmt: skip


def position_controller(
    values: Mapping[str, Any], board: Board | None, period: float | None
) -> Controller:
    """The controller a move-to's ``controller`` parameter selects: ``proportional`` (gain),
    ``trapezoid`` (the native baseline: max_speed, acceleration) or ``arf`` (the synthesized
    controller published under the name in ``arf``; until there is one, proportional), the
    last two along the straight line to the target."""
    kind = values.get("controller", "proportional")
    gain = values["gain"]
    if kind == "trapezoid":
        along: Controller = TrapezoidController(
            values["max_speed"], values.get("acceleration", 1.0)
        )
        return StraightLineController(along, gain)
    if kind == "arf":
        parameters = board.controller(values.get("arf", "")) if board is not None else None
        if parameters is not None:
            u_max = min(values["max_speed"], float(parameters["u_max"]))
            arf = ArfController(parameters, control_period=period, u_max=u_max)
            return StraightLineController(arf, gain)
    return ProportionalController(gain)


def force_controller(values: Mapping[str, Any], sign: float) -> Controller:
    """The controller a push skill's ``controller`` parameter selects (proportional if the
    skill has no such parameter), in the skill's pressing direction."""
    kind = values.get("controller", "proportional")
    if kind == "ppc":
        params = PPCParameters(steady=values.get("band", 3.0), decay=values.get("band_decay", 3.0))
        return PressingDirection(PPCController(params), sign)
    if kind == "impedance":
        return PressingDirection(ImpedanceController(values.get("compliance", 0.0005)), sign)
    return ProportionalController(values["gain"])


def build(
    kind: str,
    name: str,
    values: Mapping[str, Any],
    frames: FrameRegistry,
    tool: str,
    board: Board | None = None,
    period: float | None = None,
) -> ElementarySkill:
    """The elementary skill ``kind`` with checked parameter ``values`` (see parameters.py);
    ``board``: what the run shares with its host (synthesized controllers, requests);
    ``period``: the control period [s] (controllers that are discretized need it)."""
    frame_name = values.get("frame", "world")
    if kind == "synthesize":  # hold still while the host synthesizes a controller
        if board is not None:
            board.request(synthesis_request(name, values))
        kind = "hold_pose"
    if kind == "hold_pose":
        frame = frames.resolve(FrameRegistry.ENTRY, tool)
        pose = PoseFeature(tool, frame)
        return ElementarySkill(Constraint(name, pose, ProportionalController(values["gain"])))
    frame = frames.resolve(frame_name, tool)
    feature: Feature
    if kind in ("move", "move_rotational", "excite"):  # a velocity along or about an axis
        axis: Axis = values["axis"]
        feature_cls = AngularVelocityFeature if kind == "move_rotational" else LinearVelocityFeature
        prefix = "w" if kind == "move_rotational" else "v"
        feature = feature_cls(tool, frame, (prefix + axis[0][-1],))
        if kind != "excite":
            reference = axis[1] * values["speed"]
            return ElementarySkill(Constraint(name, feature, FeedforwardController(), reference))
        schedule = StepSchedule(values["speed"], values["min_hold"], values["max_hold"],
                                int(values["seed"]))  # fmt: skip
        constraint = Constraint(name, feature, FeedforwardController(), 0.0)
        return ElementarySkill(constraint, schedule=lambda t: axis[1] * schedule(t))
    if kind in ("push", "push_rotational"):
        axis = values["axis"]
        if kind == "push":
            feature = ForceFeature(tool, frame, ("f" + axis[0],))
            target = values["force"]
        else:
            feature = TorqueFeature(tool, frame, ("m" + axis[0][-1],))
            target = values["torque"]
        constraint = Constraint(name, feature, force_controller(values, axis[1]), axis[1] * target)
        return ElementarySkill(constraint, max_rate=values["max_speed"])
    if kind == "move_to":  # the position, keeping the orientation held at entry
        feature = PoseFeature(tool, frame, hold_entry_orientation=True)
        reference = np.concatenate([np.asarray(values["position"]), np.zeros(3)])
        controller = position_controller(values, board, period)
        constraint = Constraint(name, feature, controller, reference)
        return ElementarySkill(constraint, values["max_speed"], values["tolerance"], slice(0, 3))
    if kind == "move_to_rotational":
        feature = OrientationFeature(tool, frame, rpy_matrix(*values["rpy"]))
        constraint = Constraint(name, feature, ProportionalController(values["gain"]))
        return ElementarySkill(constraint, values["max_speed"], values["tolerance"])
    raise ValueError(f"unknown elementary kind {kind!r}")
