"""Robot profiles: the data that makes a UR5 behave differently from a Panda.

A profile is a YAML file in ``controlcore/robots/profiles``. It names the URDF (from the
``example-robot-data`` package), the flange frame the tool is mounted on, the tool, and the
properties of the robot's control interface: control rate, command/feedback latency, the
dynamics of the joint velocity servos and the interface type.
"""

from __future__ import annotations

from pathlib import Path
from typing import ClassVar, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from controlcore.errors import ConfigurationError, UnknownNameError

PROFILE_DIR = Path(__file__).parent / "profiles"


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True)


class ToolSpec(_Strict):
    """A cylindrical probe ending in a small box (the tip, e.g. a clip or a pressing pad),
    mounted on the F/T sensor at the flange. The tool centre point is the centre of the tip's
    end face."""

    length: float = Field(0.12, gt=0.0, le=0.5, description="flange to tool tip [m]")
    radius: float = Field(0.015, gt=0.0, le=0.1, description="probe radius [m]")
    tip: tuple[float, float, float] = Field(
        (0.015, 0.01, 0.006), description="half sizes of the tip box along tool x, y, z [m]"
    )
    mass: float = Field(0.4, gt=0.0, le=10.0, description="tool mass below the sensor [kg]")

    # the probe cylinder carries this share of the mass, the tip sphere the rest
    PROBE_MASS_FRACTION: ClassVar[float] = 0.9

    def center_of_mass(self) -> list[float]:
        """Centre of mass in sensor (flange) axes [m]: the probe from the flange to the tip,
        the tip box centred at ``length - tip[2]``."""
        probe = self.probe_length
        f = self.PROBE_MASS_FRACTION
        return [0.0, 0.0, f * probe / 2.0 + (1.0 - f) * (self.length - self.tip[2])]

    @property
    def probe_length(self) -> float:
        """Flange to the tip box [m]."""
        return self.length - 2.0 * self.tip[2]


class ServoSpec(_Strict):
    """Joint servo: position loop on the integrated velocity command.

    Tuned per joint at the home pose so that the commanded-velocity -> joint-velocity response
    is the second-order lag ``wn^2 / (s^2 + 2 zeta wn s + wn^2)`` with ``wn = 2 pi bandwidth``.
    """

    bandwidth_hz: float = Field(gt=0.5, le=60.0, description="natural frequency of the servo [Hz]")
    damping: float = Field(gt=0.1, le=3.0, description="damping ratio zeta [-]")
    armature: list[float] = Field(description="reflected rotor inertia per joint [kg m^2]")


class FTSensorSpec(_Strict):
    range_force: float = Field(gt=0.0, description="measurement range per force axis [N]")
    range_torque: float = Field(gt=0.0, description="measurement range per torque axis [N m]")
    noise_force: float = Field(ge=0.0, description="white noise std per force axis [N]")
    noise_torque: float = Field(ge=0.0, description="white noise std per torque axis [N m]")
    bias: tuple[float, float, float, float, float, float] = Field(
        (0.0,) * 6, description="offset of the reading [N, N m] (strain gauges drift); tared"
    )


class RobotProfile(_Strict):
    name: str
    display_name: str
    urdf: str = Field(description="URDF path inside the example-robot-data share folder")
    drop_links: list[str] = Field(default_factory=list, description="links removed (grippers)")
    flange_frame: str = Field(description="URDF link the F/T sensor and tool are mounted on")
    tool: ToolSpec = ToolSpec()
    home: list[float] = Field(description="home joint positions [rad]")
    joint_velocity_limits: list[float] = Field(description="per joint [rad/s]")
    control_rate_hz: float = Field(gt=0.0, le=2000.0)
    command_delay_cycles: int = Field(ge=0, le=50)
    feedback_delay_cycles: int = Field(ge=0, le=50)
    interface: Literal["velocity", "position"] = Field(
        description="velocity: the servo integrates the command; position: the interface sends "
        "position increments extrapolated from the last commanded position"
    )
    servo: ServoSpec
    ft_sensor: FTSensorSpec
    max_tool_speed: float = Field(gt=0.0, le=3.0, description="Cartesian speed limit [m/s]")
    reach: float = Field(gt=0.0, description="radius of the reachable sphere around the base [m]")
    min_radius: float = Field(
        ge=0.0, description="targets closer than this to the base's vertical axis are refused [m]"
    )

    @model_validator(mode="after")
    def _lengths_agree(self) -> RobotProfile:
        n = len(self.home)
        for field, values in (
            ("joint_velocity_limits", self.joint_velocity_limits),
            ("servo.armature", self.servo.armature),
        ):
            if len(values) != n:
                raise ValueError(f"{field} has {len(values)} entries, home has {n}")
        if any(v <= 0.0 for v in self.joint_velocity_limits):
            raise ValueError("joint_velocity_limits must be positive")
        return self

    @property
    def control_period(self) -> float:
        """Control period T [s]."""
        return 1.0 / self.control_rate_hz


def available_profiles() -> list[str]:
    return sorted(p.stem for p in PROFILE_DIR.glob("*.yaml"))


def load_profile(name: str) -> RobotProfile:
    """Load a bundled profile by name (``ur5``, ``panda``, ``xarm7``)."""
    path = PROFILE_DIR / f"{name}.yaml"
    if not path.is_file():
        raise UnknownNameError("robot profile", name, available_profiles())
    return profile_from_file(path)


def profile_from_file(path: Path) -> RobotProfile:
    try:
        data = yaml.safe_load(path.read_text())
        return RobotProfile.model_validate(data)
    except (yaml.YAMLError, ValidationError) as exc:
        raise ConfigurationError(f"invalid robot profile {path.name}: {exc}") from exc
