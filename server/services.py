"""What the app builds in its lifespan and hands to the routes (no module-level state)."""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

from fastapi import Request

from server.broadcast import Broadcaster
from server.hub import Hub
from server.remote import RemoteLoop, RemoteRuntime
from server.settings import Settings
from server.sweeps import SweepService
from server.tuning import TuningService
from server.viewer import SceneViewer

if TYPE_CHECKING:
    from server.data import DataServices


@dataclass
class Services:
    settings: Settings
    runtime: RemoteRuntime  # the cell's runtime, in its control process
    viewer: SceneViewer | None
    hub: Hub  # publish(topic, payload) from any thread reaches the stream's subscribers
    broadcaster: Broadcaster
    tuning: TuningService  # identification jobs and syntheses, on a thread of their own
    sweeps: SweepService  # transferability sweeps, on a worker beside the loop
    data: DataServices  # persistence, programs, recordings, jobs (``PUT /cell`` swaps the
    # runtime, loop and viewer above, so read them from here each time, not once)

    @property
    def loop(self) -> RemoteLoop:
        """The paced loop of the runtime's control process."""
        return self.runtime.loop

    def swap_runtime(self, runtime: RemoteRuntime) -> None:
        """A new cell (its control process already running): the old process ends and the
        stream follows (the caller holds the cell's lock; the 3D view is rebuilt by the
        caller)."""
        old, self.runtime = self.runtime, runtime
        self.broadcaster.follow(runtime)
        old.close()


def get_services(request: Request) -> Services:
    services: Services = request.app.state.services
    return services
