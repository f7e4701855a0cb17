"""Settings from ``TASKBENCH_*`` environment variables, overridden by CLI flags."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated, Literal

import platformdirs
from pydantic import Field, SecretStr, field_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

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
    stream_send_timeout_s: float = Field(
        5.0, gt=0.0, le=600.0, description="a stream client whose frame is not taken within "
        "this time is dropped"
    )  # fmt: skip
    stream_backlog: int = Field(
        256, ge=1, le=100_000, description="discrete messages (events ...) a stream client may "
        "fall behind before it is dropped"
    )  # fmt: skip
    control_rate_hz: float | None = Field(
        None, gt=0.0, le=1000.0, description="run the control loop at this rate instead of the "
        "profile's (physics stays at 1 kHz, so 1000 / rate must be a whole number)"
    )  # fmt: skip
    loop_priority: int | None = Field(
        None, ge=1, le=99, description="real-time (SCHED_FIFO) priority of the control thread; "
        "Linux, needs CAP_SYS_NICE (root or docker --cap-add SYS_NICE)"
    )  # fmt: skip
    auth: bool = Field(True, description="require bearer tokens (off only for local development)")
    admin_token: SecretStr | None = Field(
        None, description="secret of the token 'admin' (else one is generated at first start)"
    )
    allowed_origins: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="other origins whose pages may call the API "
        "(comma-separated; empty: the workbench's own origin only)"
    )  # fmt: skip
    log_format: Literal["text", "json"] = Field("text", description="text or JSON lines")
    access_log: bool = Field(True, description="log every HTTP request")

    @field_validator("allowed_origins", mode="before")
    @classmethod
    def _comma_separated(cls, value: object) -> object:
        if isinstance(value, str):
            return [o.strip().rstrip("/") for o in value.split(",") if o.strip()]
        return value

    @field_validator("robot")
    @classmethod
    def _known_robot(cls, value: str) -> str:
        return known_robot(value)

    @field_validator("admin_token")
    @classmethod
    def _long_enough(cls, value: SecretStr | None) -> SecretStr | None:
        if value is None or not value.get_secret_value().strip():
            return None  # unset, or set to "" (as compose passes an unset variable)
        if len(value.get_secret_value()) < 16:
            raise ValueError("admin_token must be at least 16 characters")
        return value

    @field_validator("control_rate_hz")
    @classmethod
    def _whole_physics_steps(cls, value: float | None) -> float | None:
        if value is not None and abs(1000.0 / value - round(1000.0 / value)) > 1e-9:
            raise ValueError(f"1000 / {value} Hz is not a whole number of 1 kHz physics steps")
        return value


def known_robot(value: str) -> str:
    """``value`` if it names a robot profile; ValueError listing the known ones otherwise."""
    known = available_profiles()
    if value not in known:
        raise ValueError(f"unknown robot profile {value!r}; known: {', '.join(known)}")
    return value
