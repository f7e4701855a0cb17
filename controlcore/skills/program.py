"""The programs a run accepts: a quick ``move_to`` of the tool centre point (a full pose,
for jogging and tests) or a ``program`` document built from skills (see ``document``)."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

import numpy as np
from pydantic import BaseModel, ConfigDict, Discriminator, Field, Tag

from controlcore.errors import ProgramError
from controlcore.robots.profile import RobotProfile
from controlcore.sim.scene import CellSpec
from controlcore.skills.document import ProgramDocument


class _Model(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, allow_inf_nan=False)


Coordinate = Annotated[float, Field(ge=-10.0, le=10.0)]  # [m], a cell is not larger
Angle = Annotated[float, Field(ge=-2 * math.pi, le=2 * math.pi)]  # [rad]


class PoseTarget(_Model):
    position: tuple[Coordinate, Coordinate, Coordinate] = Field(
        description="tool centre point in world [m]"
    )
    rpy: tuple[Angle, Angle, Angle] | None = Field(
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


def _program_kind(value: Any) -> str:
    """The tag of a program; a document without ``kind`` is a move-to, as it always was."""
    kind = value.get("kind", "move_to") if isinstance(value, dict) else getattr(value, "kind", "")
    return kind if kind in PROGRAM_KINDS else "move_to"


PROGRAM_KINDS = ("move_to", "program")
Program = Annotated[
    Annotated[MoveToProgram, Tag("move_to")] | Annotated[ProgramDocument, Tag("program")],
    Discriminator(_program_kind),
]


def check_program(program: MoveToProgram, profile: RobotProfile, cell: CellSpec) -> None:
    """Checks of a move-to program against the attached robot and cell, before anything
    moves. Raises ProgramError naming the offending field.
    """
    p = np.asarray(program.target.position)
    distance = math.hypot(*p)
    if distance > profile.reach:
        raise ProgramError(
            "program.target.position",
            f"{distance:.3f} m from the robot base, beyond the {profile.display_name}'s reach "
            f"of {profile.reach:.3f} m",
        )
    radius = math.hypot(p[0], p[1])
    if radius < profile.min_radius:
        raise ProgramError(
            "program.target.position",
            f"{radius:.3f} m from the robot's base axis, inside the "
            f"{profile.min_radius:.3f} m the {profile.display_name} cannot reach around itself",
        )
    floor = cell.table.top_height  # the tcp is the lowest point of the tool
    if p[2] < floor:
        raise ProgramError(
            "program.target.position",
            f"z = {p[2]:.3f} m is below the table surface (lowest allowed {floor:.3f} m)",
        )
    plate = cell.plate
    footprint = plate.half_size + max(profile.tool.tip[0], profile.tool.tip[1])
    over_plate = max(abs(p[0] - plate.center[0]), abs(p[1] - plate.center[1])) < footprint
    if over_plate and p[2] < plate.top_height:
        raise ProgramError(
            "program.target.position",
            f"z = {p[2]:.3f} m is inside the plate (lowest allowed above it "
            f"{plate.top_height:.3f} m); pressing on it is a force task, not a move",
        )
    if program.max_speed > profile.max_tool_speed:
        raise ProgramError(
            "program.max_speed",
            f"{program.max_speed} m/s exceeds the {profile.display_name}'s tool speed limit of "
            f"{profile.max_tool_speed} m/s",
        )
