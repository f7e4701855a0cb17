"""Prometheus metrics of one app, in its own registry (no process-global state).

The control process counts the loop's periods into a histogram in shared memory; it, the
counts and the queue depths are read from the live objects when ``/metrics`` is scraped.
"""

from __future__ import annotations

from collections.abc import Iterator
from typing import TYPE_CHECKING

from fastapi import APIRouter, Request
from fastapi.responses import Response
from prometheus_client import (
    CONTENT_TYPE_LATEST,
    CollectorRegistry,
    Counter,
    Histogram,
    generate_latest,
)
from prometheus_client.core import (
    CounterMetricFamily,
    GaugeMetricFamily,
    HistogramMetricFamily,
    Metric,
)
from prometheus_client.registry import Collector
from prometheus_client.utils import floatToGoString

if TYPE_CHECKING:
    from server.remote import RemoteLoop
    from server.services import Services

HTTP_BUCKETS = (0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1.0, 2.5, 10.0)


class Metrics:
    def __init__(self) -> None:
        self.registry = CollectorRegistry(auto_describe=True)
        self.http_requests = Counter(
            "taskbench_http_requests",
            "HTTP requests by method, route template and status.",
            ["method", "route", "status"],
            registry=self.registry,
        )
        self.http_duration = Histogram(
            "taskbench_http_request_duration_seconds",
            "Time to answer an HTTP request, by method and route template.",
            ["method", "route"],
            buckets=HTTP_BUCKETS,
            registry=self.registry,
        )

    def watch(self, services: Services) -> None:
        """Report the loop's, the runtime's and the stream's state on every scrape."""
        self.registry.register(_LiveCollector(services))

    def exposition(self) -> bytes:
        return generate_latest(self.registry)


class _LiveCollector(Collector):
    def __init__(self, services: Services) -> None:
        self.services = services

    def collect(self) -> Iterator[Metric]:
        loop, runtime = self.services.loop, self.services.runtime
        broadcaster = self.services.broadcaster
        yield loop_period(loop)
        yield CounterMetricFamily("taskbench_loop_ticks", "Control ticks run.", value=loop.ticks)
        yield CounterMetricFamily(
            "taskbench_loop_overruns",
            "Ticks that started more than one period late (the schedule then restarts).",
            value=loop.overruns,
        )
        yield CounterMetricFamily(
            "taskbench_loop_errors", "Control ticks that raised.", value=loop.errors
        )
        yield GaugeMetricFamily(
            "taskbench_runtime_command_queue_depth",
            "Commands submitted and not yet taken by the control tick.",
            value=runtime.command_queue_depth,
        )
        clients = list(broadcaster.clients)
        yield GaugeMetricFamily(
            "taskbench_stream_clients", "Connected WebSocket stream clients.", value=len(clients)
        )
        depth = GaugeMetricFamily(
            "taskbench_stream_queue_depth",
            "Frames waiting in the stream clients' send queues: the largest and the total.",
            labels=["stat"],
        )
        depths = [c.depth for c in clients]
        depth.add_metric(["max"], max(depths, default=0))
        depth.add_metric(["total"], sum(depths))
        yield depth
        sent, skipped, dropped = broadcaster.totals()
        yield CounterMetricFamily(
            "taskbench_stream_frames_sent", "Frames sent to stream clients.", value=sent
        )
        yield CounterMetricFamily(
            "taskbench_stream_frames_skipped",
            "Sample frames replaced by a newer one before a slow client took them.",
            value=skipped,
        )
        yield CounterMetricFamily(
            "taskbench_stream_clients_dropped",
            "Stream clients closed for not keeping up.",
            value=dropped,
        )


def loop_period(loop: RemoteLoop) -> HistogramMetricFamily:
    """The loop's period histogram; the buckets are fractions of the target period."""
    counts, total = loop.histogram()
    bounds = [floatToGoString(b) for b in loop.buckets] + ["+Inf"]
    return HistogramMetricFamily(
        "taskbench_loop_period_seconds",
        "Wall-clock time between the starts of consecutive control ticks.",
        buckets=list(zip(bounds, counts, strict=True)),
        sum_value=total,
    )


router = APIRouter(tags=["operations"])


@router.get(
    "/metrics",
    response_class=Response,
    responses={200: {"content": {CONTENT_TYPE_LATEST: {}}, "description": "Prometheus text"}},
)
def metrics(request: Request) -> Response:
    """Loop timing, queue depths, stream clients and HTTP requests, in the Prometheus text
    exposition format."""
    exposition: Metrics = request.app.state.metrics
    return Response(exposition.exposition(), media_type=CONTENT_TYPE_LATEST)
