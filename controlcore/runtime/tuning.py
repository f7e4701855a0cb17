"""The host side of the self-tuning loop: identification jobs fed from the runtime's
telemetry, and the controller requests of ``synthesize`` skills fulfilled by a synthesis
service (worker processes).

``poll()`` does one round: feed every job, submit new requests, and for every finished
synthesis publish the controller on the board under the requested name, lower the model's
threshold by 25 % and raise ``synthesized`` (or ``synthesis_failed``) for the program. It never
runs inside the control tick: the server calls it from its own thread a few times a second,
headless callers between ticks.
"""

from __future__ import annotations

import logging
import time
from dataclasses import dataclass, field
from typing import Any

from controlcore.errors import SynthesisInputError
from controlcore.identification.job import IdentificationJob
from controlcore.runtime.access import RuntimeAccess
from controlcore.skills.board import ControllerRequest
from controlcore.synthesis.service import SynthesisRequest, SynthesisService

log = logging.getLogger(__name__)


@dataclass
class Tuning:
    """One request and what became of it."""

    request: ControllerRequest
    job_id: str | None = None
    state: str = "queued"  # queued, running, succeeded, failed
    error: str | None = None
    controller_id: str | None = None
    threshold: float | None = None  # the model's threshold after it succeeded
    result: dict[str, Any] = field(default_factory=dict)  # delta, poles, steps


class TuningHost:
    def __init__(self, runtime: RuntimeAccess, service: SynthesisService, time_limit: float = 30.0):
        self.runtime = runtime
        self.service = service
        self.time_limit = time_limit
        self.jobs: dict[str, IdentificationJob] = {}  # by model name
        self.tunings: list[Tuning] = []

    def identify(self, job: IdentificationJob) -> None:
        """Feed ``job`` from now on; its model is published under ``job.spec.model``."""
        self.jobs[job.spec.model] = job
        self.runtime.watch(job.spec.watch)

    def poll(self) -> None:
        for job in self.jobs.values():
            job.poll(self.runtime)
        for request in self.runtime.board.take_requests():
            self.tunings.append(self._submit(request))
        for tuning in self.tunings:
            if tuning.state in ("queued", "running") and tuning.job_id is not None:
                self._check(tuning)

    @property
    def busy(self) -> bool:
        """A synthesis is pending."""
        return any(t.state in ("queued", "running") for t in self.tunings)

    def wait(self, timeout: float = 120.0) -> None:
        """Block until no synthesis is pending (unpaced callers: the simulated robot would
        otherwise outrun the worker; a paced runtime never needs this)."""
        deadline = time.monotonic() + timeout
        while self.busy and time.monotonic() < deadline:
            time.sleep(0.02)
            self.poll()

    def _submit(self, request: ControllerRequest) -> Tuning:
        tuning = Tuning(request)
        job = self.jobs.get(request.model)
        if job is None:
            return self._fail(tuning, f"no identification of model {request.model!r} runs")
        try:
            synthesis = SynthesisRequest.for_model(
                job.result_model(), request.u_max, request.x0, request.rho, request.theta_max,
                self.runtime.profile.control_rate_hz, self.time_limit,
            )  # fmt: skip
        except SynthesisInputError as exc:
            return self._fail(tuning, str(exc))
        tuning.job_id = self.service.submit(synthesis)
        log.info("synthesis %s for %s from model %s", tuning.job_id, request.controller,
                 request.model)  # fmt: skip
        return tuning

    def _check(self, tuning: Tuning) -> None:
        assert tuning.job_id is not None
        status = self.service.status(tuning.job_id)
        tuning.state = status.state if status.state != "cancelled" else "failed"
        if status.state == "succeeded" and status.controller_id is not None:
            result = self.service.store.load(status.controller_id)
            board = self.runtime.board
            board.publish_controller(tuning.request.controller, result.to_dict())
            tuning.threshold = board.lower_threshold(tuning.request.model)
            tuning.controller_id = status.controller_id
            poles = [[p.real, p.imag] for p in result.closed_loop_poles]
            tuning.result = {"delta": result.delta, "steps": len(status.progress), "poles": poles}
            self.runtime.signal("synthesized")
        elif status.done:
            self._fail(tuning, status.error or status.state)

    def _fail(self, tuning: Tuning, reason: str) -> Tuning:
        tuning.state, tuning.error = "failed", reason
        log.warning("controller %s not synthesized: %s", tuning.request.controller, reason)
        self.runtime.signal("synthesis_failed")
        return tuning
