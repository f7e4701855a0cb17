"""A constraint: a feature space, a controller and a reference, at a priority."""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from controlcore.controllers.base import Controller
from controlcore.itasc.features.base import Feature
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import RobotKinematics
from controlcore.sim.cell import Measurement

Vector = NDArray[np.float64]


class Constraint:
    """``Psi qd = controller(y, reference)`` on the feature's selected axes.

    priority: 0 is the highest; constraints on one priority share a level of the solver.
    weight: per-axis row weight (scalar or shape (m,)), to make mixed units comparable.
    """

    def __init__(
        self,
        name: str,
        feature: Feature,
        controller: Controller,
        reference: ArrayLike = 0.0,
        priority: int = 0,
        weight: ArrayLike = 1.0,
    ) -> None:
        if priority < 0:
            raise ValueError(f"constraint {name}: priority must be >= 0, got {priority}")
        m = len(feature.axes)
        self.name = name
        self.feature = feature
        self.controller = controller
        self.priority = priority
        self.reference = self._vector(reference, m, "reference")
        self.weights = self._vector(weight, m, "weight")
        if np.any(self.weights <= 0.0):
            raise ValueError(f"constraint {name}: weights must be > 0")
        self.measured = np.zeros(m)  # y of the last tick
        self.rate = np.zeros(m)  # controller output of the last tick

    def _vector(self, value: ArrayLike, m: int, what: str) -> Vector:
        v = np.asarray(value, dtype=float)
        if v.ndim == 0:
            v = np.full(m, float(v))
        if v.shape != (m,):
            raise ValueError(f"constraint {self.name}: {what} has shape {v.shape}, axes are {m}")
        return v

    def set_reference(self, reference: ArrayLike) -> None:
        self.reference = self._vector(reference, len(self.feature.axes), "reference")

    def enter(self, kin: RobotKinematics) -> None:
        self.feature.enter(kin)
        self.controller.reset()

    def task(self, kin: RobotKinematics, m: Measurement, dt: float) -> Task:
        y = self.feature.value(kin, m)
        self.measured = y
        self.rate = self.controller.update(y, self.reference, dt)
        return Task(self.name, self.feature.jacobian(kin), self.rate, self.weights)

    def error(self) -> Vector:
        """reference - measured of the last tick, in the feature's unit."""
        return self.reference - self.measured
