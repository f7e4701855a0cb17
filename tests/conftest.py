"""Shared fixtures: robot models are built once per session (they are immutable)."""

from __future__ import annotations

from collections.abc import Iterator
from functools import cache
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from controlcore.robots import RobotDescription, RobotKinematics, RobotProfile, load_description
from controlcore.robots import load_profile as _load_profile
from tests.data_client import data_client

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


@pytest.fixture(scope="module")
def data_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A data directory shared by the tests of one module."""
    return tmp_path_factory.mktemp("data")


@pytest.fixture(scope="module")
def api(data_dir: Path) -> Iterator[TestClient]:
    """The app on ``data_dir`` (UR5, 10x real time, no 3D view), for one module."""
    with data_client(data_dir) as client:
        yield client
