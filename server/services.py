"""What the app builds in its lifespan and hands to the routes (no module-level state)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from fastapi import Request

from controlcore.runtime.runtime import Runtime
from server.loop import ControlLoop
from server.settings import Settings
from server.viewer import SceneViewer

if TYPE_CHECKING:
    from server.data import DataServices


@dataclass
class Services:
    settings: Settings
    runtime: Runtime
    loop: ControlLoop
    viewer: SceneViewer | None
    data: DataServices  # persistence, programs, recordings, jobs (``PUT /cell`` swaps the
    # runtime, loop and viewer above, so read them from here each time, not once)


def get_services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services
