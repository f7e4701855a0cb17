"""Geometry of the simulated cell: table and compliant plate (shared by MuJoCo and the 3D view)."""

from __future__ import annotations

import math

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


class LatchFixtureSpec(BaseModel):
    """A seat for a clip or a handle: a 35 mm wide rail along its local y axis on a compliant
    mount, with an end stop and a lip at its local +x end, on a latch spring about its local y.

    A tip slid along +x on the rail goes under the lip and hits the stop (a force along x);
    turned about -y while seated, it is caught between lip and rail and turns the latch against
    its spring, so the torque about y rises until it snaps. ``yaw`` turns the whole fixture
    about the world z axis: 0 gives the DIN rail (slide along x, snap about y), pi/2 the door
    lock slot (slide along y, pivot about x).
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    center: tuple[float, float] = Field(description="centre of the top surface x, y [m]")
    yaw: float = Field(0.0, ge=-math.pi, le=math.pi, description="about world z [rad]")
    width: float = Field(0.035, gt=0.0, le=0.1, description="along local x [m]")
    length: float = Field(0.2, gt=0.0, le=1.0, description="along local y [m]")
    top_height: float = Field(0.06, gt=0.0, le=1.0, description="top surface z at rest [m]")
    stop_height: float = Field(0.018, gt=0.0, le=0.05, description="end stop above the top [m]")
    stop_width: float = Field(0.006, gt=0.0, le=0.05, description="end stop along x [m]")
    lip_gap: float = Field(
        0.013, gt=0.0, le=0.05, description="rail top to the lip's underside [m]"
    )
    lip_length: float = Field(0.008, gt=0.0, le=0.05, description="lip overhang along -x [m]")
    stiffness: float = Field(20000.0, gt=0.0, le=1e7, description="mount stiffness x, z [N/m]")
    tilt_stiffness: float = Field(
        3.0, gt=0.0, le=1e4, description="latch spring about y, the tip turns against it [N m/rad]"
    )
    damping_ratio: float = Field(0.5, ge=0.0, le=5.0)
    mass: float = Field(0.3, gt=0.0, le=20.0, description="[kg]")

    def frame(self) -> pin.SE3:
        """Top surface centre, axes turned by ``yaw`` (local x: the sliding direction)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        rotation = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
        return pin.SE3(rotation, np.array([self.center[0], self.center[1], self.top_height]))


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
    """The object frames a cell offers programs besides the world: ``plate`` and one per
    fixture (``din_rail``, ``door_lock``: top surface centre, x along the sliding direction)."""
    frames = {"plate": plate_frame(cell)}
    for name, fixture in cell.fixtures().items():
        frames[name] = fixture.frame()
    return frames


class CellSpec(BaseModel):
    """Everything about the cell that is not the robot."""

    model_config = ConfigDict(extra="forbid", frozen=True)

    table: TableSpec = TableSpec()
    plate: PlateSpec = PlateSpec()
    din_rail: LatchFixtureSpec | None = LatchFixtureSpec(center=(0.45, 0.25))
    door_lock: LatchFixtureSpec | None = LatchFixtureSpec(center=(0.45, -0.25), yaw=math.pi / 2)
    physics_dt: float = Field(0.001, gt=0.0, le=0.001, description="physics step [s] (>= 1 kHz)")
    link_collisions: bool = Field(
        False,
        description="let the robot's links (not only the tool tip) collide with table and plate; "
        "costs about a third of the physics time",
    )
    seed: int = Field(0, description="seed of the sensor noise")

    def fixtures(self) -> dict[str, LatchFixtureSpec]:
        """The latch fixtures present, by name."""
        named = {"din_rail": self.din_rail, "door_lock": self.door_lock}
        return {name: f for name, f in named.items() if f is not None}
