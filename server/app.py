"""The FastAPI application: built by :func:`create_app`, services created in the lifespan."""

from __future__ import annotations

import asyncio
import contextlib
import dataclasses
import gc
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager

from fastapi import Depends, FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.responses import FileResponse
from fastapi.staticfiles import StaticFiles

import controlcore
from controlcore.sweep import JsonDirectoryStore
from server import errors
from server.auth import authorize, document_security
from server.broadcast import Broadcaster
from server.data import DataServices
from server.events import EventWatcher
from server.hub import Hub
from server.metrics import Metrics
from server.metrics import router as metrics_router
from server.observe import RequestObserver
from server.routes import (
    cell,
    jobs,
    programs,
    recordings,
    runs,
    safety,
    skills,
    stream,
    sweeps,
    system,
    tokens,
    tuning,
)  # fmt: skip
from server.services import Services
from server.settings import Settings
from server.store.controllers import DatabaseControllerStore
from server.sweeps import SweepService, SweepStatus
from server.tokens import TokenStore
from server.tuning import TuningService
from server.viewer import SceneViewer

log = logging.getLogger(__name__)

API_PREFIX = "/api/v1"


def open_tokens(settings: Settings) -> TokenStore:
    """The token store; at first start (or with TASKBENCH_ADMIN_TOKEN) the admin token, and a
    login address printed for a generated one."""
    store = TokenStore(settings.data_dir / "auth.db")
    if settings.auth:
        given = settings.admin_token.get_secret_value() if settings.admin_token else None
        secret = store.ensure_admin(given)
        if secret is not None:
            host = "127.0.0.1" if settings.host in ("0.0.0.0", "::") else settings.host
            print(f"taskbench: admin login  http://{host}:{settings.port}/?token={secret}",
                  flush=True)  # fmt: skip
    return store


def create_app(settings: Settings | None = None) -> FastAPI:
    settings = settings or Settings()

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        settings.data_dir.mkdir(parents=True, exist_ok=True)
        app.state.tokens = open_tokens(settings)
        data = DataServices.open(settings)
        runtime = data.cell.build_runtime()  # in its control process, its loop running
        metrics = Metrics()
        viewer = (
            SceneViewer(runtime, settings.host, settings.viser_port) if settings.viewer else None
        )
        hub = Hub()
        broadcaster = Broadcaster(runtime, hub, EventWatcher(runtime, hub), settings.stream_backlog)
        controllers = DatabaseControllerStore(
            data.store.controllers, lambda: app.state.services.runtime.profile.name, "position"
        )
        tuning = TuningService(
            lambda: app.state.services.runtime, hub, controllers,
            models=data.store.models, applied=data.store.controllers,
        )  # fmt: skip

        def sweep_progress(status: SweepStatus) -> None:
            hub.publish("sweep", {**dataclasses.asdict(status), "state": status.state.value})

        sweeps = SweepService(JsonDirectoryStore(settings.data_dir / "sweeps"), workers=1,
                              publish=sweep_progress)  # fmt: skip
        services = Services(
            settings=settings, runtime=runtime, viewer=viewer, hub=hub,
            broadcaster=broadcaster, tuning=tuning, sweeps=sweeps, data=data,
        )  # fmt: skip
        metrics.watch(services)
        app.state.services, app.state.metrics = services, metrics
        # what start-up built lives as long as the app: keep it out of the cyclic collector,
        # whose full passes over it take hundreds of ms
        gc.collect()
        gc.freeze()
        data.start(services)
        tuning.start()
        producer = asyncio.create_task(broadcaster.run(), name="taskbench-stream")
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
            producer.cancel()
            with contextlib.suppress(asyncio.CancelledError):
                await producer
            tuning.close()
            sweeps.close()
            data.stop()
            if services.viewer is not None:
                services.viewer.stop()
            services.runtime.close()  # last: the others read it until they stop
            gc.unfreeze()

    app = FastAPI(
        title="taskbench",
        version=controlcore.__version__,
        description="Task-space robot control workbench: programs, runs and live streams.",
        lifespan=lifespan,
        dependencies=[Depends(authorize)],  # the one place access is decided (server/auth.py)
    )
    app.state.settings = settings
    errors.install(app)
    app.add_middleware(RequestObserver, access_log=settings.access_log)
    if settings.allowed_origins:  # else no CORS headers: the page's own origin only
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.allowed_origins,
            allow_methods=["GET", "POST", "PUT", "PATCH", "DELETE"],
            allow_headers=["Authorization", "Content-Type", "Idempotency-Key"],
        )
    app.include_router(system.router, prefix=API_PREFIX)
    app.include_router(runs.router, prefix=API_PREFIX)
    app.include_router(skills.router, prefix=API_PREFIX)
    app.include_router(stream.router, prefix=API_PREFIX)
    app.include_router(safety.router, prefix=API_PREFIX)
    app.include_router(tuning.router, prefix=API_PREFIX)
    app.include_router(sweeps.router, prefix=API_PREFIX)
    app.include_router(tokens.router, prefix=API_PREFIX)
    for data_router in (programs, cell, jobs, recordings):
        app.include_router(data_router.router, prefix=API_PREFIX)
    app.include_router(metrics_router)
    web_dir = settings.web_dir
    if (web_dir / "index.html").is_file():
        app.mount("/web", StaticFiles(directory=web_dir), name="web")

        @app.get("/", include_in_schema=False)
        def index() -> FileResponse:
            return FileResponse(web_dir / "index.html")
    else:
        log.warning("no workbench page in %s; serving the API only", web_dir)
    document_security(app)
    return app
