"""The simulated robot cell: MuJoCo physics behind a robot-like control interface.

One :meth:`SimCell.step` is one control cycle of the robot: the command enters the command
delay line, the delayed command drives the joint servos for ``control_period / physics_dt``
physics steps, the sensors are sampled and the sample enters the feedback delay line. What the
controller gets back is the measurement ``feedback_delay_cycles`` old, as from a real robot.
"""

from __future__ import annotations

import math
from typing import NamedTuple

import mujoco
import numpy as np
from numpy.typing import NDArray

from controlcore.errors import ConfigurationError
from controlcore.robots.description import RobotDescription
from controlcore.robots.profile import RobotProfile
from controlcore.sim.delay_line import DelayLine
from controlcore.sim.model_builder import (
    FORCE_SENSOR,
    TCP_SITE,
    TORQUE_SENSOR,
    CellModel,
    build_cell_model,
)
from controlcore.sim.scene import CellSpec

Vector = NDArray[np.float64]


class Measurement(NamedTuple):
    """What the robot reports in one cycle.

    ``wrench`` is the wrench acting on the tool from below the sensor (contact, tool gravity,
    tool inertia), in the sensor frame (= flange frame): [fx, fy, fz, mx, my, mz] [N, N m].
    MuJoCo evaluates sensors before it integrates a step, so the wrench is one physics step
    (1 ms) older than ``q`` and ``qd``: a sensor latency of 1 ms on every robot.
    """

    t: float  # sample time [s]
    q: Vector  # shape (nq,) [rad]
    qd: Vector  # shape (nq,) [rad/s]
    wrench: Vector  # shape (6,)


class SimCell:
    def __init__(
        self,
        profile: RobotProfile,
        description: RobotDescription,
        cell: CellSpec | None = None,
    ) -> None:
        self.profile = profile
        self.spec = cell or CellSpec()
        self.cell_model: CellModel = build_cell_model(profile, description, self.spec)
        self.model = self.cell_model.model
        self.data = mujoco.MjData(self.model)
        ratio = profile.control_period / self.spec.physics_dt
        self.substeps = round(ratio)
        if self.substeps < 1 or abs(ratio - self.substeps) > 1e-9:
            raise ConfigurationError(
                f"control period {profile.control_period} s is not a whole multiple of the "
                f"physics step {self.spec.physics_dt} s"
            )
        self.nq = len(self.cell_model.joint_names)
        self._qi = _as_slice(self.cell_model.qpos_index)
        self._vi = _as_slice(self.cell_model.dof_index)
        self._lower = self.model.jnt_range[
            [self.model.joint(n).id for n in self.cell_model.joint_names], 0
        ]
        self._upper = self.model.jnt_range[
            [self.model.joint(n).id for n in self.cell_model.joint_names], 1
        ]
        force_adr = int(self.model.sensor(FORCE_SENSOR).adr[0])
        if int(self.model.sensor(TORQUE_SENSOR).adr[0]) != force_adr + 3:
            raise ConfigurationError("force and torque sensor readings must be adjacent")
        self._wrench_slice = slice(force_adr, force_adr + 6)
        self._velocity_interface = profile.interface == "velocity"
        self._tcp_site = int(self.model.site(TCP_SITE).id)
        self._rng = np.random.default_rng(self.spec.seed)
        self._noise = np.array(
            [profile.ft_sensor.noise_force] * 3 + [profile.ft_sensor.noise_torque] * 3
        )
        self._noise_block = np.zeros((0, 6))  # pre-drawn sensor noise, used row by row
        self._bias = np.asarray(profile.ft_sensor.bias, dtype=float)
        self._noise_row = 0
        self._range = np.array(
            [profile.ft_sensor.range_force] * 3 + [profile.ft_sensor.range_torque] * 3
        )
        self._zero = np.zeros(self.nq)
        self._command: DelayLine[Vector] = DelayLine(profile.command_delay_cycles, self._zero)
        self._feedback: DelayLine[Measurement] = DelayLine(
            profile.feedback_delay_cycles,
            Measurement(0.0, self._zero, self._zero, np.zeros(6)),
        )
        self._q_ref = np.zeros(self.nq)
        self._dropout = 0  # cycles the feedback stays frozen (fault injection)
        self._speed_scaling = 1.0
        self._last: Measurement  # the last report, set by reset()
        self.reset(np.asarray(profile.home, dtype=float))

    @property
    def time(self) -> float:
        """Simulated time [s]."""
        return float(self.data.time)

    def reset(self, q: Vector) -> Measurement:
        """Put the robot at rest at ``q`` (shape (nq,)) and empty the delay lines."""
        if q.shape != (self.nq,):
            raise ConfigurationError(f"reset q has shape {q.shape}, expected ({self.nq},)")
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[self._qi] = q
        self._q_ref = q.copy()
        if self._velocity_interface:
            self.data.act[:] = q  # the servo's integrated reference
        else:
            self.data.ctrl[:] = q
        mujoco.mj_forward(self.model, self.data)
        self._command.fill(self._zero)
        sample = self._sample()
        self._feedback.fill(sample)
        self._last, self._dropout = sample, 0
        return sample

    def step(self, qd_command: Vector) -> Measurement:
        """Run one control cycle with the joint velocity command ``qd_command`` [rad/s]."""
        applied = self._command.push(qd_command * self._speed_scaling)
        if self._velocity_interface:
            self.data.ctrl[:] = applied
        else:  # position increments, extrapolated from the last commanded position
            q_ref = self._q_ref
            q_ref += applied * self.profile.control_period
            np.minimum(q_ref, self._upper, out=q_ref)
            np.maximum(q_ref, self._lower, out=q_ref)
            self.data.ctrl[:] = q_ref
        mujoco.mj_step(self.model, self.data, nstep=self.substeps)
        fresh = self._feedback.push(self._sample())
        if self._dropout > 0:
            self._dropout -= 1
            return self._last  # the robot repeats its last report
        self._last = fresh
        return fresh

    @property
    def speed_scaling(self) -> float:
        """The robot's speed override (the pendant's slider): commands are scaled by it."""
        return self._speed_scaling

    @speed_scaling.setter
    def speed_scaling(self, value: float) -> None:
        if not (math.isfinite(value) and 0.0 < value <= 1.0):
            raise ConfigurationError(f"speed_scaling must be in (0, 1], got {value}")
        self._speed_scaling = float(value)

    def halt(self) -> None:
        """Stop now: the commands still on their way to the robot are discarded (as a
        protective stop does), so the servos hold from the next cycle."""
        self._command.fill(self._zero)
        if not self._velocity_interface:
            self._q_ref[:] = self.data.qpos[self._qi]

    def drop_feedback(self, cycles: int) -> None:
        """Fault injection: the next ``cycles`` reports repeat the last one (a stalled sensor
        or a lost connection), while the physics goes on."""
        if cycles < 0:
            raise ConfigurationError(f"dropout cycles must be >= 0, got {cycles}")
        self._dropout = cycles

    def _sample(self) -> Measurement:
        d = self.data
        if self._noise_row == len(self._noise_block):
            self._noise_block = self._noise * self._rng.standard_normal((1024, 6)) + self._bias
            self._noise_row = 0
        wrench = self._noise_block[self._noise_row].copy()
        self._noise_row += 1
        # MuJoCo reports what the flange exerts on the tool; the sensor shows the opposite.
        wrench -= d.sensordata[self._wrench_slice]
        np.minimum(wrench, self._range, out=wrench)  # the sensor saturates at its range
        np.maximum(wrench, -self._range, out=wrench)
        return Measurement(float(d.time), d.qpos[self._qi].copy(), d.qvel[self._vi].copy(), wrench)

    # --- ground truth, for the 3D view and for tests --------------------------------------
    def true_q(self) -> Vector:
        return np.array(self.data.qpos[self._qi])

    def true_tcp_pose(self) -> tuple[Vector, Vector]:
        """Position (3,) and rotation matrix (3, 3) of the tcp site, from MuJoCo."""
        return (
            np.array(self.data.site_xpos[self._tcp_site]),
            np.array(self.data.site_xmat[self._tcp_site]).reshape(3, 3),
        )

    def plate_deflection(self) -> float:
        """Downward deflection of the plate from rest [m]."""
        return -float(self.data.qpos[self.cell_model.plate_qpos])

    def contact_count(self) -> int:
        return int(self.data.ncon)


def _as_slice(index: np.ndarray) -> slice | np.ndarray:
    """Contiguous indices as a slice (a view instead of a gather)."""
    start = int(index[0])
    if np.array_equal(index, np.arange(start, start + len(index))):
        return slice(start, start + len(index))
    return index
