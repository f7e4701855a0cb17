"""What a runtime does once, before its first tick: load the compiled kernels, so the first
tick of a run does not wait for them, and zero the F/T sensor."""

from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc.features.pose import PoseFeature
from controlcore.itasc.frames import FrameRegistry
from controlcore.itasc.resolver import TaskSpaceResolver
from controlcore.itasc.task import Task
from controlcore.robots.kinematics import SENSOR_FRAME, TCP_FRAME, RobotKinematics
from controlcore.runtime.safety import violation
from controlcore.sensing.bias import estimate_bias
from controlcore.sensing.tool_gravity import ToolGravity
from controlcore.sim.cell import Measurement, SimCell


def warm_up(
    kin: RobotKinematics, home: NDArray[np.float64], frames: FrameRegistry,
    resolver: TaskSpaceResolver, tool_gravity: ToolGravity,
) -> None:  # fmt: skip
    """Run the solver, feature, tool-weight and safety kernels once, at ``home``."""
    kin.update(home)
    PoseFeature(TCP_FRAME, frames.resolve("world", TCP_FRAME)).jacobian(kin)
    contact = tool_gravity.contact(np.zeros(6), np.eye(3))
    unbounded, box = np.full_like(home, np.inf), np.full(3, np.inf)
    violation(home, contact, kin.placement(TCP_FRAME)[0], -unbounded, unbounded, -box, box,
              math.inf, math.inf)  # fmt: skip
    jac = kin.jacobian(TCP_FRAME)
    for rows in (jac, np.array(jac)):  # read-only (shared) and private Jacobians
        task = Task.unweighted("warm-up", rows, np.zeros(6))
        resolver.resolve([[task]], kin.lower * 0.0)
        resolver.resolve([[task], [task]], kin.lower * 0.0)


def tare(
    cell: SimCell, kin: RobotKinematics, tool_gravity: ToolGravity, cycles: int
) -> tuple[Measurement, NDArray[np.float64]]:
    """Hold still for ``cycles`` control cycles in free space; the last measurement, and the
    sensor bias: the mean reading less the tool's weight."""
    wrenches, rotations = [], []
    zero = np.zeros(kin.nv)
    for _ in range(max(1, cycles)):
        m = cell.step(zero)
        kin.update(m.q)
        wrenches.append(m.wrench)
        rotations.append(kin.placement(SENSOR_FRAME)[1])
    return m, estimate_bias(wrenches, rotations, tool_gravity)
