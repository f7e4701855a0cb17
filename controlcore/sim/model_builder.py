"""Build the MuJoCo model of a cell from the robot's URDF.

MuJoCo compiles the same processed URDF that Pinocchio reads (collision STL meshes only), then
the cell is added with ``MjSpec``: table, plate on a spring, tool with an F/T sensor at the
flange, and one servo actuator per joint tuned from the robot profile.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass

import mujoco
import numpy as np

from controlcore.errors import ConfigurationError
from controlcore.robots.description import RobotDescription
from controlcore.robots.profile import RobotProfile
from controlcore.sim.fixtures import PLATE_JOINT, add_latch_fixture, add_plate
from controlcore.sim.scene import CellSpec

TOOL_BODY = "tool"
SENSOR_SITE = "ft_sensor"
TCP_SITE = "tcp"
FORCE_SENSOR = "ft_force"
TORQUE_SENSOR = "ft_torque"

# contype / conaffinity bits: the robot touches the environment, not itself.
_ROBOT_BITS = (1, 0)
_ENV_BITS = (0, 1)
_STIFF_CONTACT = (0.002, 1.0)  # solref: time constant [s], damping ratio
TIP_FRICTION = 0.2  # sliding friction of the tool tip (MuJoCo takes the larger of two geoms)


@dataclass(frozen=True)
class CellModel:
    model: mujoco.MjModel
    joint_names: tuple[str, ...]
    qpos_index: np.ndarray  # shape (nq_robot,) indices into qpos
    dof_index: np.ndarray  # shape (nq_robot,) indices into qvel
    plate_qpos: int
    servo_kp: np.ndarray  # shape (nq_robot,) [N m / rad]
    servo_kv: np.ndarray  # shape (nq_robot,) [N m s / rad]


def _robot_spec(description: RobotDescription) -> mujoco.MjSpec:
    root = ET.fromstring(description.urdf_xml)
    for link in root.iter("link"):
        for visual in link.findall("visual"):
            link.remove(visual)
    ext = ET.SubElement(root, "mujoco")
    ET.SubElement(ext, "compiler", discardvisual="true", fusestatic="false", strippath="false")
    return mujoco.MjSpec.from_string(ET.tostring(root, encoding="unicode"))


def _add_cell(spec: mujoco.MjSpec, profile: RobotProfile, cell: CellSpec) -> None:
    spec.option.timestep = cell.physics_dt
    spec.option.integrator = mujoco.mjtIntegrator.mjINT_IMPLICITFAST
    for geom in spec.geoms:  # the robot's own links
        geom.contype, geom.conaffinity = _ROBOT_BITS if cell.link_collisions else (0, 0)
    for body in spec.bodies:
        body.gravcomp = 1.0  # the robot controller compensates its own links' gravity

    world = spec.worldbody
    table = cell.table
    world.add_geom(
        name="table",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=list(table.half_extents),
        pos=list(table.box_center),
        rgba=[0.55, 0.45, 0.35, 1.0],
        contype=_ENV_BITS[0],
        conaffinity=_ENV_BITS[1],
        solref=list(_STIFF_CONTACT),
    )

    add_plate(world, cell.plate, _ENV_BITS, _STIFF_CONTACT)
    for name, fixture in cell.fixtures().items():
        add_latch_fixture(world, name, fixture, _ENV_BITS, _STIFF_CONTACT)

    flange = spec.body(profile.flange_frame)
    if flange is None:
        raise ConfigurationError(f"flange body {profile.flange_frame!r} missing in MuJoCo model")
    tool = profile.tool
    tool_body = flange.add_body(name=TOOL_BODY, gravcomp=1.0)  # payload configured on the robot
    tool_body.add_geom(
        name="tool_probe",
        type=mujoco.mjtGeom.mjGEOM_CYLINDER,
        size=[tool.radius, tool.probe_length / 2.0, 0.0],
        pos=[0.0, 0.0, tool.probe_length / 2.0],
        mass=tool.mass * tool.PROBE_MASS_FRACTION,
        contype=0,
        conaffinity=0,
        rgba=[0.2, 0.2, 0.25, 1.0],
    )
    tool_body.add_geom(
        name="tool_tip",
        type=mujoco.mjtGeom.mjGEOM_BOX,
        size=list(tool.tip),
        friction=[TIP_FRICTION, 0.005, 0.0001],
        pos=[0.0, 0.0, tool.length - tool.tip[2]],
        mass=tool.mass * (1.0 - tool.PROBE_MASS_FRACTION),
        contype=_ROBOT_BITS[0],
        conaffinity=_ROBOT_BITS[1],
        solref=list(_STIFF_CONTACT),
        rgba=[0.9, 0.4, 0.1, 1.0],
    )
    tool_body.add_site(name=SENSOR_SITE, pos=[0.0, 0.0, 0.0])
    tool_body.add_site(name=TCP_SITE, pos=[0.0, 0.0, tool.length])
    spec.add_sensor(
        name=FORCE_SENSOR,
        type=mujoco.mjtSensor.mjSENS_FORCE,
        objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname=SENSOR_SITE,
    )
    spec.add_sensor(
        name=TORQUE_SENSOR,
        type=mujoco.mjtSensor.mjSENS_TORQUE,
        objtype=mujoco.mjtObj.mjOBJ_SITE,
        objname=SENSOR_SITE,
    )


def _joint_inertia_at(
    model: mujoco.MjModel, qpos_index: np.ndarray, dof_index: np.ndarray, q: np.ndarray
) -> np.ndarray:
    data = mujoco.MjData(model)
    data.qpos[qpos_index] = q
    mujoco.mj_forward(model, data)
    full = np.zeros((model.nv, model.nv))
    mujoco.mj_fullM(model, data, full)
    return np.diag(full)[dof_index]


def build_cell_model(
    profile: RobotProfile, description: RobotDescription, cell: CellSpec
) -> CellModel:
    spec = _robot_spec(description)
    joint_names = tuple(
        j.name
        for j in spec.joints
        if j.type in (mujoco.mjtJoint.mjJNT_HINGE, mujoco.mjtJoint.mjJNT_SLIDE)
    )
    if len(joint_names) != len(profile.home):
        raise ConfigurationError(
            f"profile {profile.name}: {len(profile.home)} home values for {len(joint_names)} joints"
        )
    for joint, armature in zip(spec.joints, profile.servo.armature, strict=True):
        joint.armature = armature
    _add_cell(spec, profile, cell)
    plain = spec.compile()
    qpos_index = np.array([plain.joint(n).qposadr[0] for n in joint_names])
    dof_index = np.array([plain.joint(n).dofadr[0] for n in joint_names])
    inertia = _joint_inertia_at(plain, qpos_index, dof_index, np.asarray(profile.home))

    wn = 2.0 * math.pi * profile.servo.bandwidth_hz
    kp = inertia * wn**2
    kv = inertia * 2.0 * profile.servo.damping * wn
    for name, kp_i, kv_i in zip(joint_names, kp, kv, strict=True):
        actuator = spec.add_actuator(name=f"servo_{name}", target=name)
        actuator.trntype = mujoco.mjtTrn.mjTRN_JOINT
        if profile.interface == "velocity":
            actuator.set_to_intvelocity(kp=float(kp_i), kv=float(kv_i), inheritrange=True)
            actuator.actearly = True  # the integrated reference acts within the same step
        else:
            actuator.set_to_position(kp=float(kp_i), kv=float(kv_i), inheritrange=True)
    model = spec.compile()
    return CellModel(
        model=model,
        joint_names=joint_names,
        qpos_index=qpos_index,
        dof_index=dof_index,
        plate_qpos=int(model.joint(PLATE_JOINT).qposadr[0]),
        servo_kp=kp,
        servo_kv=kv,
    )
