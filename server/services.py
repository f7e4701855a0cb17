"""What the app builds in its lifespan and hands to the routes (no module-level state)."""

from __future__ import annotations

from dataclasses import dataclass

from fastapi import Request

from controlcore.runtime.runtime import Runtime
from server.broadcast import Broadcaster
from server.hub import Hub
from server.loop import ControlLoop
from server.settings import Settings
from server.sweeps import SweepService
from server.tuning import TuningService
from server.viewer import SceneViewer


@dataclass
class Services:
    settings: Settings
    runtime: Runtime
    loop: ControlLoop
    viewer: SceneViewer | None
    hub: Hub  # publish(topic, payload) from any thread reaches the stream's subscribers
    broadcaster: Broadcaster
    tuning: TuningService  # identification jobs and syntheses, on a thread of their own
    sweeps: SweepService  # transferability sweeps, on a worker beside the loop


def get_services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services
