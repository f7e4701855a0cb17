"""The inline program format accepted today: a single "move to" of the tool centre point.

The full hierarchical skill model replaces this module's union with its own; a ``move_to``
program stays valid as a one-skill program.
"""

from __future__ import annotations

import math
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Field

from controlcore.errors import ProgramError
from controlcore.robots.profile import RobotProfile
from controlcore.sim.scene import CellSpec


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


class PoseTarget(_Model):
    position: tuple[float, float, float] = Field(description="tool centre point in world [m]")
    rpy: tuple[float, float, float] | None = Field(
        None,
        description="roll, pitch, yaw of the tool frame in world [rad] (fixed axes x-y-z); "
        "omitted: keep the orientation held at the start of the move",
    )


class Tolerance(_Model):
    position: float = Field(0.001, gt=0.0, le=0.1, description="[m]")
    orientation: float = Field(0.01, gt=0.0, le=0.5, description="[rad]")


class MoveToProgram(_Model):
    kind: Literal["move_to"] = "move_to"
    name: str = Field("move to", min_length=1, max_length=200)
    target: PoseTarget
    max_speed: float = Field(0.25, gt=0.0, le=2.0, description="tool speed limit [m/s]")
    max_angular_speed: float = Field(1.0, gt=0.0, le=6.0, description="[rad/s]")
    gain: float = Field(3.0, gt=0.0, le=50.0, description="proportional gain [1/s]")
    tolerance: Tolerance = Tolerance()
    settle_time: float = Field(0.1, ge=0.0, le=5.0, description="time inside tolerance [s]")
    timeout: float = Field(20.0, gt=0.0, le=600.0, description="[s] of simulated time")


Program = MoveToProgram


def check_program(program: Program, profile: RobotProfile, cell: CellSpec) -> None:
    """Checks against the attached robot and cell, before anything moves.

    Raises ProgramError naming the offending field.
    """
    p = np.asarray(program.target.position)
    distance = float(np.linalg.norm(p))
    if distance > profile.reach:
        raise ProgramError(
            "program.target.position",
            f"{distance:.3f} m from the robot base, beyond the {profile.display_name}'s reach "
            f"of {profile.reach:.3f} m",
        )
    floor = cell.table.top_height + profile.tool.tip_radius
    if p[2] < floor:
        raise ProgramError(
            "program.target.position",
            f"z = {p[2]:.3f} m is below the table surface (lowest allowed {floor:.3f} m)",
        )
    if program.target.rpy is not None and any(abs(a) > 2 * math.pi for a in program.target.rpy):
        raise ProgramError("program.target.rpy", "angles must lie within [-2 pi, 2 pi] rad")
