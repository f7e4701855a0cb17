"""The FastAPI application: built by :func:`create_app`, services created in the lifespan."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

import controlcore
from controlcore.runtime.runtime import Runtime
from server import errors
from server.loop import ControlLoop
from server.routes import runs, safety, skills, stream, system
from server.services import Services
from server.settings import Settings
from server.viewer import SceneViewer

log = logging.getLogger(__name__)

API_PREFIX = "/api/v1"


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        runtime = Runtime(settings.robot)
        loop = ControlLoop(runtime, settings.realtime_factor)
        viewer = (
            SceneViewer(runtime, settings.host, settings.viser_port) if settings.viewer else None
        )
        app.state.services = Services(settings, runtime, loop, viewer)
        loop.start()
        if viewer is not None:
            viewer.start()
        log.info(
            "taskbench: %s at %.0f Hz, data in %s",
            runtime.profile.display_name,
            runtime.profile.control_rate_hz,
            settings.data_dir,
        )
        try:
            yield
        finally:
            loop.stop()
            if viewer is not None:
                viewer.stop()

    app = FastAPI(
        title="taskbench",
        version=controlcore.__version__,
        description="Task-space robot control workbench: programs, runs and live streams.",
        lifespan=lifespan,
    )
    errors.install(app)
    app.include_router(system.router, prefix=API_PREFIX)
    app.include_router(runs.router, prefix=API_PREFIX)
    app.include_router(skills.router, prefix=API_PREFIX)
    app.include_router(stream.router, prefix=API_PREFIX)
    app.include_router(safety.router, prefix=API_PREFIX)
    web_dir = settings.web_dir
    if (web_dir / "index.html").is_file():
        app.mount("/web", StaticFiles(directory=web_dir), name="web")

        @app.get("/", include_in_schema=False)
        def index() -> FileResponse:
            return FileResponse(web_dir / "index.html")
    else:
        log.warning("no workbench page in %s; serving the API only", web_dir)

    return app
