"""Robot profiles and kinematic models."""

from controlcore.robots.description import RobotDescription, load_description
from controlcore.robots.kinematics import (
    SENSOR_FRAME,
    TCP_FRAME,
    RobotKinematics,
    quat_wxyz,
    tool_offset,
)
from controlcore.robots.profile import RobotProfile, available_profiles, load_profile

__all__ = [
    "SENSOR_FRAME",
    "TCP_FRAME",
    "RobotDescription",
    "RobotKinematics",
    "RobotProfile",
    "available_profiles",
    "load_description",
    "load_profile",
    "quat_wxyz",
    "tool_offset",
]
