"""The cell's fixtures as MuJoCo bodies: the plate on a spring, and the latch fixtures (DIN
rail, door lock slot) on compliant mounts. Their compliance is exact (joint springs) and their
contacts stiff, so the force the tool feels is the spring's."""

from __future__ import annotations

import math

import mujoco

from controlcore.sim.scene import LatchFixtureSpec, PlateSpec

PLATE_BODY = "plate"
PLATE_JOINT = "plate_spring"
FIXTURE_FRICTION = 0.2  # a plastic clip or handle on a metal rail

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


def add_latch_fixture(world: mujoco.MjsBody, name: str, fixture: LatchFixtureSpec, bits: Bits,
                      solref: Solref) -> None:  # fmt: skip
    """The rail, its end stop and lip on a body with two springs (local x, z) and the latch
    hinge (local y); see :class:`LatchFixtureSpec`."""
    thickness = 0.008
    half_yaw = fixture.yaw / 2.0
    body = world.add_body(
        name=name,
        pos=[fixture.center[0], fixture.center[1], fixture.top_height - thickness / 2],
        quat=[math.cos(half_yaw), 0.0, 0.0, math.sin(half_yaw)],
    )
    sag = fixture.mass * 9.81 / fixture.stiffness
    k, zeta, mass = fixture.stiffness, fixture.damping_ratio, fixture.mass
    _spring(body, f"{name}_x", [1.0, 0.0, 0.0], k, zeta, mass, 0.0)
    _spring(body, f"{name}_z", [0.0, 0.0, 1.0], k, zeta, mass, sag)
    inertia = fixture.mass * fixture.width**2 / 12.0  # about y, of the rail's cross-section
    omega = math.sqrt(fixture.tilt_stiffness / inertia)
    body.add_joint(
        name=f"{name}_latch",
        type=mujoco.mjtJoint.mjJNT_HINGE,
        axis=[0.0, 1.0, 0.0],
        pos=[0.0, 0.0, thickness / 2],  # about the top surface's centre line
        stiffness=fixture.tilt_stiffness,
        damping=2.0 * zeta * omega * inertia,
    )
    common = dict(type=mujoco.mjtGeom.mjGEOM_BOX, contype=bits[0], conaffinity=bits[1],
                  solref=list(solref), rgba=[0.75, 0.75, 0.7, 1.0],
                  friction=[FIXTURE_FRICTION, 0.005, 0.0001])  # fmt: skip
    w, length, stop = fixture.width, fixture.length, fixture.stop_width
    body.add_geom(name=f"{name}_rail", size=[w / 2, length / 2, thickness / 2],
                  mass=mass * 0.8, **common)  # fmt: skip
    body.add_geom(
        name=f"{name}_stop",
        size=[stop / 2, length / 2, fixture.stop_height / 2],
        pos=[w / 2 - stop / 2, 0.0, thickness / 2 + fixture.stop_height / 2],
        mass=mass * 0.15,
        **common,
    )
    lip = 0.003  # [m] thickness
    body.add_geom(
        name=f"{name}_lip",
        size=[fixture.lip_length / 2, length / 2, lip / 2],
        pos=[w / 2 - stop - fixture.lip_length / 2, 0.0, thickness / 2 + fixture.lip_gap + lip / 2],
        mass=mass * 0.05,
        **common,
    )
