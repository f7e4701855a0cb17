"""Shared fixtures: robot models are built once per session (they are immutable)."""

from __future__ import annotations

from functools import cache

import pytest

from controlcore.robots import RobotDescription, RobotKinematics, RobotProfile, load_description
from controlcore.robots import load_profile as _load_profile

ROBOTS = ("ur5", "panda", "xarm7")


@cache
def robot(name: str) -> tuple[RobotProfile, RobotDescription]:
    profile = _load_profile(name)
    return profile, load_description(profile)


@pytest.fixture(params=ROBOTS)
def robot_name(request: pytest.FixtureRequest) -> str:
    name: str = request.param
    return name


@pytest.fixture
def kinematics(robot_name: str) -> RobotKinematics:
    profile, description = robot(robot_name)
    return RobotKinematics(description, profile)
