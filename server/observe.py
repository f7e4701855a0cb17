"""Request middleware: count, time and log every HTTP request by its route template.

A pure ASGI middleware (no response buffering). The route label is the matched route's path
template (``/api/v1/runs/{run_id}``), so the metric's cardinality stays bounded; requests no
route matched are labelled ``unmatched``.
"""

from __future__ import annotations

import logging
import time
from typing import Any

from fastapi.routing import iter_route_contexts
from starlette.types import ASGIApp, Message, Receive, Scope, Send

from server.metrics import Metrics

access = logging.getLogger("taskbench.access")


def route_template(app: Any, route: object) -> str:
    """The full path template of ``route`` (what the router put in ``scope["route"]``; the
    route object of an included router knows only its own part of the path)."""
    templates: dict[int, str] | None = getattr(app.state, "route_templates", None)
    if templates is None:
        templates = {
            id(c.original_route): c.path_format or c.path or "unmatched"
            for c in iter_route_contexts(app.routes)
        }
        app.state.route_templates = templates
    return templates.get(id(route), "unmatched") if route is not None else "unmatched"


class RequestObserver:
    def __init__(self, app: ASGIApp, access_log: bool = True) -> None:
        self.app = app
        self.access_log = access_log

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        started = time.perf_counter()
        status = 500  # if the app raises before it answers

        async def observed_send(message: Message) -> None:
            nonlocal status
            if message["type"] == "http.response.start":
                status = message["status"]
            await send(message)

        try:
            await self.app(scope, receive, observed_send)
        finally:
            duration = time.perf_counter() - started
            template = route_template(scope["app"], scope.get("route"))
            method = scope["method"]
            metrics: Metrics | None = getattr(scope["app"].state, "metrics", None)
            if metrics is not None:
                metrics.http_requests.labels(method, template, str(status)).inc()
                metrics.http_duration.labels(method, template).observe(duration)
            if self.access_log:
                access.info(
                    "%s %s %d %.1f ms", method, scope["path"], status, duration * 1e3,
                    extra={"method": method, "path": scope["path"], "route": template,
                           "status": status, "duration_ms": round(duration * 1e3, 3)},
                )  # fmt: skip
