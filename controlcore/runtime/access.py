"""What the hosts of a run (identification, tuning) need of a runtime: a :class:`Runtime` in
this process has it, and so has the web server's handle on a runtime in a control process."""

from __future__ import annotations

from typing import Any, Protocol

from controlcore.robots.profile import RobotProfile
from controlcore.runtime.telemetry import TelemetryRing
from controlcore.skills.board import ControllerRequest


class BoardAccess(Protocol):
    def publish_model_error(self, model: str, error: float) -> None: ...

    def lower_threshold(self, model: str, factor: float = ...) -> float: ...

    def publish_controller(self, name: str, parameters: dict[str, Any]) -> None: ...

    def take_requests(self) -> list[ControllerRequest]: ...


class RuntimeAccess(Protocol):
    @property
    def profile(self) -> RobotProfile: ...

    @property
    def telemetry(self) -> TelemetryRing: ...

    @property
    def board(self) -> BoardAccess: ...

    def signal(self, event: str) -> None: ...

    def watch(self, selector: str | None) -> None: ...
