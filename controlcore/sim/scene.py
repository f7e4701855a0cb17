"""Geometry of the simulated cell: table and compliant plate (shared by MuJoCo and the 3D view)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
from pydantic import BaseModel, ConfigDict, Field


class PlateSpec(BaseModel):
    """A square plate on a vertical spring: the compliant environment the tool presses on."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    center: tuple[float, float] = Field((0.45, 0.0), description="plate centre x, y [m]")
    half_size: float = Field(0.12, gt=0.0, le=0.5, description="half edge length [m]")
    thickness: float = Field(0.02, gt=0.0, le=0.2, description="[m]")
    top_height: float = Field(0.10, gt=0.0, le=1.0, description="top surface z at rest [m]")
    stiffness: float = Field(18200.0, gt=0.0, le=1e7, description="spring stiffness [N/m]")
    damping_ratio: float = Field(0.3, ge=0.0, le=5.0, description="spring damping ratio [-]")
    mass: float = Field(0.3, gt=0.0, le=20.0, description="moving plate mass [kg]")


class DinRailSpec(BaseModel):
    """A top-hat rail (35 mm) along y on a compliant mount, with an end stop at +x: a clip
    slid along +x on it goes under the stop's lip and hits the stop; turned about -y while
    seated, it is caught between lip and rail and turns the rail's latch against a spring, so
    the torque about y rises until the clip snaps."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    center: tuple[float, float] = Field((0.45, 0.25), description="rail centre x, y [m]")
    width: float = Field(0.035, gt=0.0, le=0.1, description="along x [m]")
    length: float = Field(0.2, gt=0.0, le=1.0, description="along y [m]")
    top_height: float = Field(0.06, gt=0.0, le=1.0, description="top surface z at rest [m]")
    stop_height: float = Field(0.018, gt=0.0, le=0.05, description="end stop above the top [m]")
    lip_gap: float = Field(0.013, gt=0.0, le=0.05, description="rail top to the lip's underside [m]")
    lip_length: float = Field(0.008, gt=0.0, le=0.05, description="lip overhang along -x [m]")
    stop_width: float = Field(0.006, gt=0.0, le=0.05, description="end stop along x [m]")
    stiffness: float = Field(20000.0, gt=0.0, le=1e7, description="mount stiffness x, z [N/m]")
    tilt_stiffness: float = Field(
        3.0, gt=0.0, le=1e4, description="latch spring about y, the clip turns against it [N m/rad]"
    )
    damping_ratio: float = Field(0.5, ge=0.0, le=5.0)
    mass: float = Field(0.3, gt=0.0, le=20.0, description="[kg]")


class TableSpec(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)

    half_extents: tuple[float, float, float] = (0.6, 0.6, 0.02)
    center: tuple[float, float] = (0.25, 0.0)
    top_height: float = 0.0

    @property
    def box_center(self) -> tuple[float, float, float]:
        return (self.center[0], self.center[1], self.top_height - self.half_extents[2])


def plate_frame(cell: CellSpec) -> pin.SE3:
    """Frame on the plate's top surface centre at rest, axes parallel to the world's."""
    p = cell.plate
    return pin.SE3(np.eye(3), np.array([p.center[0], p.center[1], p.top_height]))


def cell_frames(cell: CellSpec) -> dict[str, pin.SE3]:
    """The object frames a cell offers programs besides the world: ``plate`` and, if there
    is one, ``din_rail`` (top surface centre, world-aligned)."""
    frames = {"plate": plate_frame(cell)}
    rail = cell.din_rail
    if rail is not None:
        frames["din_rail"] = pin.SE3(
            np.eye(3), np.array([rail.center[0], rail.center[1], rail.top_height])
        )
    return frames


class CellSpec(BaseModel):
    """Everything about the cell that is not the robot."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    table: TableSpec = TableSpec()
    plate: PlateSpec = PlateSpec()
    din_rail: DinRailSpec | None = DinRailSpec()
    physics_dt: float = Field(0.001, gt=0.0, le=0.001, description="physics step [s] (>= 1 kHz)")
    link_collisions: bool = Field(
        False,
        description="let the robot's links (not only the tool tip) collide with table and plate; "
        "costs about a third of the physics time",
    )
    seed: int = Field(0, description="seed of the sensor noise")
