"""Identification and synthesis jobs of the server, on a thread of their own.

A thread polls a few times a second: it feeds the identification job from the runtime's
telemetry, serves the controller requests of programs (``synthesize`` skills, through the
tuning host) and the syntheses started over the API (worker processes), and publishes their
states on the hub's ``identification`` and ``synthesis`` topics. Nothing here runs in the
control loop.
"""

from __future__ import annotations

import logging
import threading
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from controlcore.controllers.arf import ArfController
from controlcore.errors import RuntimeStateError, UnknownNameError
from controlcore.identification.job import IdentificationJob, IdentificationSpec, model_dict
from controlcore.identification.kernel import warm_up
from controlcore.identification.modal import ModalModel
from controlcore.runtime.tuning import TuningHost
from controlcore.synthesis.result import SynthesisResult
from controlcore.synthesis.service import JobStatus, SynthesisRequest, SynthesisService
from controlcore.synthesis.simulation import simulate_step
from controlcore.synthesis.store import ControllerStore
from server.hub import Hub
from server.remote import RemoteRuntime
from server.store.artifacts import ArtifactStore

log = logging.getLogger(__name__)

POLL_S = 0.2  # a reading five times a second
APPLIED = "applied"  # the axis tag of applied controllers in the controller store


@dataclass
class Identification:
    id: str
    job: IdentificationJob
    robot: str
    started: float = field(default_factory=time.time)
    stopped: float | None = None

    @property
    def state(self) -> str:
        return "running" if self.stopped is None else "stopped"

    def as_dict(self, history: bool = False) -> dict[str, Any]:
        return {"id": self.id, "state": self.state, "robot": self.robot,
                "started": self.started, "stopped": self.stopped,
                **self.job.state(history).as_dict(history)}  # fmt: skip


@dataclass
class Synthesis:
    id: str
    job_id: str
    source: str  # identification id, or "model"
    model: ModalModel
    applied_as: list[str] = field(default_factory=list)


class TuningService:
    def __init__(
        self,
        runtime: Callable[[], RemoteRuntime],
        hub: Hub,
        store: ControllerStore,
        synthesis_time_limit: float = 30.0,
        models: ArtifactStore | None = None,
        applied: ArtifactStore | None = None,
    ) -> None:
        """runtime: the current runtime (the cell can be rebuilt, so it is looked up);
        store: where synthesized controllers go; models: where identified models go when
        their identification stops; applied: where applied controllers are kept by name, so
        that they are published again after a restart or a new cell of the same robot."""
        self._runtime = runtime
        self.models = models
        self.applied = applied
        self.hub = hub
        self.synthesis = SynthesisService(store, max_workers=1)
        self.time_limit = synthesis_time_limit
        self._lock = threading.Lock()
        self._identifications: dict[str, Identification] = {}
        self._syntheses: dict[str, Synthesis] = {}
        self._host: TuningHost | None = None
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="taskbench-tuning", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def close(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(2.0)
        self.synthesis.close()

    # --- identification ---------------------------------------------------------------------------
    def identify(self, spec: IdentificationSpec) -> Identification:
        """Start an identification on the current runtime; RuntimeStateError while another
        one runs (the runtime watches one skill at a time)."""
        runtime = self._runtime()
        with self._lock:
            if any(i.stopped is None for i in self._identifications.values()):
                raise RuntimeStateError("an identification is running; stop it first")
            ident = Identification(uuid.uuid4().hex[:12], IdentificationJob(spec, runtime.dt),
                                   runtime.profile.name)  # fmt: skip
            self._identifications[ident.id] = ident
            host = self._host_for(runtime)
            host.identify(ident.job)
        return ident

    def stop_identification(self, ident_id: str) -> Identification:
        with self._lock:
            ident = self._identification(ident_id)
            if ident.stopped is not None:
                raise RuntimeStateError(f"identification {ident_id} has already stopped")
            ident.stopped = time.time()
            if self.models is not None:
                job, state = ident.job, ident.job.state().as_dict()
                about = {"identification": ident.id, "model_name": job.spec.model,
                         "error": state["signal"], "samples": state["samples"]}  # fmt: skip
                self.models.put(ident.robot, job.spec.axis, model_dict(job.result_model()),
                                about)  # fmt: skip
            if self._host is not None:
                self._host.jobs.pop(ident.job.spec.model, None)
                if not self._host.jobs:
                    self._host.runtime.watch(None)
        return ident

    def identification(self, ident_id: str) -> Identification:
        with self._lock:
            return self._identification(ident_id)

    def identifications(self) -> list[Identification]:
        with self._lock:
            return list(self._identifications.values())

    def _identification(self, ident_id: str) -> Identification:
        ident = self._identifications.get(ident_id)
        if ident is None:
            raise UnknownNameError("identification", ident_id, list(self._identifications)[-20:])
        return ident

    # --- synthesis --------------------------------------------------------------------------------
    def synthesize(
        self, source: str, model: ModalModel, u_max: float, x0_box: tuple[float, ...],
        rho: float, theta_max: float,
    ) -> Synthesis:  # fmt: skip
        """SynthesisInputError at ``x0_box`` if it covers fewer states than the plant has
        (a longer box is cut to the plant's states)."""
        rate = self._runtime().profile.control_rate_hz
        request = SynthesisRequest.for_model(model, u_max, x0_box, rho, theta_max, rate,
                                             self.time_limit)  # fmt: skip
        job_id = self.synthesis.submit(request)
        synthesis = Synthesis(uuid.uuid4().hex[:12], job_id, source, model)
        with self._lock:
            self._syntheses[synthesis.id] = synthesis
        return synthesis

    def synthesis_state(self, synthesis_id: str) -> tuple[Synthesis, JobStatus]:
        with self._lock:
            synthesis = self._syntheses.get(synthesis_id)
            if synthesis is None:
                raise UnknownNameError("synthesis", synthesis_id, list(self._syntheses)[-20:])
        return synthesis, self.synthesis.status(synthesis.job_id)

    def syntheses(self) -> list[tuple[Synthesis, JobStatus]]:
        with self._lock:
            items = list(self._syntheses.values())
        return [(s, self.synthesis.status(s.job_id)) for s in items]

    def result(self, synthesis_id: str) -> SynthesisResult:
        """The synthesized controller; RuntimeStateError unless the synthesis succeeded."""
        _, status = self.synthesis_state(synthesis_id)
        if status.state != "succeeded" or status.controller_id is None:
            raise RuntimeStateError(f"synthesis {synthesis_id} is {status.state}, no result")
        return self.synthesis.store.load(status.controller_id)

    def apply(self, synthesis_id: str, name: str) -> SynthesisResult:
        """Publish the controller under ``name``: move-to skills with ``controller: arf`` and
        ``arf: name`` load it from their next entry."""
        result = self.result(synthesis_id)
        runtime = self._runtime()
        runtime.board.publish_controller(name, result.to_dict())
        if self.applied is not None:
            about = {"name": name, "synthesis": synthesis_id}
            self.applied.put(runtime.profile.name, APPLIED, result.to_dict(), about,
                             f"{APPLIED}-{name}")  # fmt: skip
        with self._lock:
            self._syntheses[synthesis_id].applied_as.append(name)
        return result

    def cancel(self, synthesis_id: str) -> JobStatus:
        synthesis, status = self.synthesis_state(synthesis_id)
        if status.done:
            raise RuntimeStateError(f"synthesis {synthesis_id} has already ended ({status.state})")
        return self.synthesis.cancel(synthesis.job_id)

    # --- the thread -------------------------------------------------------------------------------
    def _host_for(self, runtime: RemoteRuntime) -> TuningHost:
        """The tuning host of the current runtime (a new one after the cell was rebuilt)."""
        if self._host is None or self._host.runtime is not runtime:
            self._host = TuningHost(runtime, self.synthesis, self.time_limit)
            self._republish(runtime)
        return self._host

    def _republish(self, runtime: RemoteRuntime) -> None:
        """The controllers applied before for this robot, on the new runtime's board."""
        if self.applied is None:
            return
        for artifact in reversed(self.applied.find(runtime.profile.name, APPLIED)):
            runtime.board.publish_controller(str(artifact.metadata["name"]), artifact.data)

    def _run(self) -> None:
        with self._lock:
            self._host_for(self._runtime())  # applied controllers published from the start
        warm_up()  # the filter's kernels, compiled here rather than in the first poll
        while not self._stop.wait(POLL_S):
            try:
                self._poll()
            except Exception:  # keep polling; the next round may succeed
                log.exception("identification / synthesis poll failed")

    def _poll(self) -> None:
        with self._lock:
            host = self._host_for(self._runtime())
            host.poll()
            running = [i for i in self._identifications.values() if i.stopped is None]
        for ident in running:
            self.hub.publish("identification", ident.as_dict())
        for synthesis, status in self.syntheses():
            if not status.done or status.finished is None or time.time() - status.finished < 1.0:
                self.hub.publish("synthesis", synthesis_dict(synthesis, status))


def synthesis_dict(
    synthesis: Synthesis, status: JobStatus, result: SynthesisResult | None = None
) -> dict[str, Any]:
    steps = list(status.progress)
    out: dict[str, Any] = {
        "id": synthesis.id, "state": status.state, "source": synthesis.source,
        "model": model_dict(synthesis.model), "steps": steps,
        "delta": max((s["delta"] for s in steps if s.get("feasible")), default=None),
        "error": status.error, "applied_as": list(synthesis.applied_as),
    }  # fmt: skip
    if result is not None:
        out["result"] = {
            "delta": result.delta, "u_max": result.u_max, "x0_box": list(result.x0_box),
            "closed_loop_poles": [[p.real, p.imag] for p in result.closed_loop_poles],
            "acceptance": result.acceptance.to_dict(), "stats": result.stats.to_dict(),
            "step_response": predicted_step(result),
        }  # fmt: skip
    return out


def predicted_step(result: SynthesisResult) -> dict[str, Any]:
    """The certified controller on its design model: a step of the X0 box's position at the
    control rate, saturated."""
    target = result.x0_box[0]
    controller = ArfController(result)
    duration = max(1.0, 3.0 * target / result.u_max)
    response = simulate_step(result.plant, controller, target, duration, result.discrete.period)
    every = max(1, len(response.position) // 400)
    settle = response.settle_time()
    return {"t": response.times[::every].tolist(), "position": response.position[::every].tolist(),
            "command": response.command[::every].tolist(), "target": target,
            "settle_s": settle if np.isfinite(settle) else None,
            "overshoot": response.overshoot()}  # fmt: skip
