"""Settings from ``TASKBENCH_*`` environment variables, overridden by CLI flags."""

from __future__ import annotations

from pathlib import Path

import platformdirs
from pydantic import Field, field_validator
from pydantic_settings import BaseSettings, SettingsConfigDict

from controlcore.robots.profile import available_profiles


def default_data_dir() -> Path:
    return platformdirs.user_data_path("taskbench")


def default_web_dir() -> Path:
    """The ``web/`` folder of the source tree (installed images set TASKBENCH_WEB_DIR)."""
    return Path(__file__).resolve().parent.parent / "web"


class Settings(BaseSettings):
    model_config = SettingsConfigDict(env_prefix="TASKBENCH_", extra="forbid")

    host: str = Field("127.0.0.1", description="address the API binds to")
    port: int = Field(8000, ge=1, le=65535, description="API port")
    viser_port: int = Field(8080, ge=1, le=65535, description="port of the 3D view")
    data_dir: Path = Field(default_factory=default_data_dir, description="programs, runs, records")
    web_dir: Path = Field(default_factory=default_web_dir, description="the workbench page")
    robot: str = Field("ur5", description="robot profile of the simulated cell")
    realtime_factor: float = Field(
        1.0, gt=0.0, le=100.0, description="simulated seconds per wall-clock second"
    )
    viewer: bool = Field(True, description="start the viser 3D view")
    stream_rate_hz: float = Field(30.0, gt=0.0, le=200.0, description="default stream rate")

    @field_validator("robot")
    @classmethod
    def _known_robot(cls, value: str) -> str:
        return known_robot(value)


def known_robot(value: str) -> str:
    """``value`` if it names a robot profile; ValueError listing the known ones otherwise."""
    known = available_profiles()
    if value not in known:
        raise ValueError(f"unknown robot profile {value!r}; known: {', '.join(known)}")
    return value
