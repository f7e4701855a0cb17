"""The cell's fixtures as MuJoCo bodies: the plate on a spring and the DIN rail on a
compliant mount. Their compliance is exact (joint springs) and their contacts stiff, so the
force the tool feels is the spring's."""

from __future__ import annotations

import math

import mujoco

from controlcore.sim.scene import DinRailSpec, PlateSpec

PLATE_BODY = "plate"
PLATE_JOINT = "plate_spring"
RAIL_BODY = "din_rail"
RAIL_FRICTION = 0.2  # plastic clip on a zinc-plated rail

Bits = tuple[int, int]  # contype, conaffinity
Solref = tuple[float, float]


def _spring(body: mujoco.MjsBody, name: str, axis: list[float], stiffness: float,
            damping_ratio: float, mass: float, sag: float) -> None:  # fmt: skip
    """A slide joint with a spring; ``sag`` [m] offsets the rest position so that the body
    rests at 0 under its weight."""
    omega = math.sqrt(stiffness / mass)
    body.add_joint(
        name=name,
        type=mujoco.mjtJoint.mjJNT_SLIDE,
        axis=axis,
        stiffness=stiffness,
        damping=2.0 * damping_ratio * omega * mass,
        springref=sag,
    )


def add_plate(world: mujoco.MjsBody, plate: PlateSpec, bits: Bits, solref: Solref) -> None:
    center_z = plate.top_height - plate.thickness / 2.0
    body = world.add_body(name=PLATE_BODY, pos=[plate.center[0], plate.center[1], center_z])
    _spring(body, PLATE_JOINT, [0.0, 0.0, 1.0], plate.stiffness, plate.damping_ratio,
            plate.mass, plate.mass * 9.81 / plate.stiffness)  # fmt: skip
    body.add_geom(
        name="plate",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=[plate.half_size, plate.half_size, plate.thickness / 2.0],
        mass=plate.mass,
        rgba=[0.6, 0.65, 0.7, 1.0],
        contype=bits[0],
        conaffinity=bits[1],
        solref=list(solref),
    )


def add_din_rail(world: mujoco.MjsBody, rail: DinRailSpec, bits: Bits, solref: Solref) -> None:
    thickness = 0.008
    body = world.add_body(
        name=RAIL_BODY, pos=[rail.center[0], rail.center[1], rail.top_height - thickness / 2]
    )
    sag = rail.mass * 9.81 / rail.stiffness
    _spring(body, "din_rail_x", [1.0, 0.0, 0.0], rail.stiffness, rail.damping_ratio, rail.mass, 0.0)
    _spring(body, "din_rail_z", [0.0, 0.0, 1.0], rail.stiffness, rail.damping_ratio, rail.mass, sag)
    inertia = rail.mass * rail.width**2 / 12.0  # about y, of the rail's cross-section
    omega = math.sqrt(rail.tilt_stiffness / inertia)
    body.add_joint(
        name="din_rail_latch",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0.0, 1.0, 0.0],
        pos=[0.0, 0.0, thickness / 2],  # about the top surface's centre line
        stiffness=rail.tilt_stiffness,
        damping=2.0 * rail.damping_ratio * omega * inertia,
    )
    common = dict(type=mujoco.mjtGeom.mjGEOM_BOX, contype=bits[0], conaffinity=bits[1],
                  solref=list(solref), rgba=[0.75, 0.75, 0.7, 1.0],
                  friction=[RAIL_FRICTION, 0.005, 0.0001])  # fmt: skip
    body.add_geom(name="din_rail", size=[rail.width / 2, rail.length / 2, thickness / 2],
                  mass=rail.mass * 0.8, **common)  # fmt: skip
    body.add_geom(
        name="din_rail_stop",
        size=[rail.stop_width / 2, rail.length / 2, rail.stop_height / 2],
        pos=[rail.width / 2 - rail.stop_width / 2, 0.0, thickness / 2 + rail.stop_height / 2],
        mass=rail.mass * 0.15,
        **common,
    )
    lip = 0.003  # [m] thickness
    body.add_geom(
        name="din_rail_lip",
        size=[rail.lip_length / 2, rail.length / 2, lip / 2],
        pos=[rail.width / 2 - rail.stop_width - rail.lip_length / 2, 0.0,
             thickness / 2 + rail.lip_gap + lip / 2],
        mass=rail.mass * 0.05,
        **common,
    )  # fmt: skip
