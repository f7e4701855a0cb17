"""What the app builds in its lifespan and hands to the routes (no module-level state)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import TYPE_CHECKING

from fastapi import Request

from controlcore.runtime.runtime import Runtime
from server.broadcast import Broadcaster
from server.hub import Hub
from server.loop import ControlLoop
from server.settings import Settings
from server.sweeps import SweepService
from server.tuning import TuningService
from server.viewer import SceneViewer

if TYPE_CHECKING:
    from server.data import DataServices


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
    data: DataServices  # persistence, programs, recordings, jobs (``PUT /cell`` swaps the
    # runtime, loop and viewer above, so read them from here each time, not once)
    make_loop: Callable[[Runtime], ControlLoop]  # a loop with the server's settings

    def swap_runtime(self, runtime: Runtime) -> None:
        """A new cell: the old loop stops, one for ``runtime`` starts, and the stream follows
        (the caller holds the cell's lock; the 3D view is rebuilt by the caller)."""
        self.loop.stop()
        self.runtime = runtime
        self.loop = self.make_loop(runtime)
        self.broadcaster.follow(runtime, self.loop)
        self.loop.start()


def get_services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services
