"""The FastAPI application: built by :func:`create_app`, services created in the lifespan."""

from __future__ import annotations

import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import FastAPI
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

import controlcore
from server import errors
from server.data import DataServices
from server.loop import ControlLoop
from server.routes import cell, jobs, programs, recordings, runs, safety, skills, stream, system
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
        data = DataServices.open(settings)
        runtime = data.cell.build_runtime()
        loop = ControlLoop(runtime, settings.realtime_factor)
        viewer = (
            SceneViewer(runtime, settings.host, settings.viser_port) if settings.viewer else None
        )
        services = app.state.services = Services(settings, runtime, loop, viewer, data)
        loop.start()
        data.start(services)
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
            services.loop.stop()
            data.stop()
            if services.viewer is not None:
                services.viewer.stop()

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
    for data_router in (programs, cell, jobs, recordings):
        app.include_router(data_router.router, prefix=API_PREFIX)
    web_dir = settings.web_dir
    if (web_dir / "index.html").is_file():
        app.mount("/web", StaticFiles(directory=web_dir), name="web")

        @app.get("/", include_in_schema=False)
        def index() -> FileResponse:
            return FileResponse(web_dir / "index.html")
    else:
        log.warning("no workbench page in %s; serving the API only", web_dir)

    return app
