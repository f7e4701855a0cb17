"""MES jobs: requests to run a stored program with parameters, queued first in, first out.

The records thread calls :meth:`JobDispatcher.dispatch` every period: when the cell has no
open run it starts the oldest queued job's run. When that run ends the job takes the run's
outcome (succeeded, failed; stopped -> cancelled; interrupted) and its webhook, if any, is
sent.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import logging
from typing import Any

from pydantic import AnyHttpUrl, BaseModel, ConfigDict, Field

from controlcore.errors import ProgramError, RuntimeStateError, UnknownNameError
from controlcore.runtime.run import RunStatus
from server.catalog.parameters import blame_parameter
from server.catalog.programs import ProgramCatalog
from server.catalog.skills import SkillCatalog
from server.cell import CellControl
from server.services import Services
from server.store.jobs import Job, JobStatus, JobStore, WebhookState
from server.store.quality import QualityStore
from server.store.runs import StoredRun
from server.webhook import WebhookSender

log = logging.getLogger(__name__)

_OUTCOME = {
    RunStatus.SUCCEEDED: JobStatus.SUCCEEDED,
    RunStatus.FAILED: JobStatus.FAILED,
    RunStatus.FAULTED: JobStatus.FAILED,  # the safety layer or the e-stop ended it
    RunStatus.STOPPED: JobStatus.CANCELLED,
    RunStatus.INTERRUPTED: JobStatus.INTERRUPTED,
}


class JobCreate(BaseModel):
    model_config = ConfigDict(extra="forbid")

    program_name: str = Field(description="a stored or built-in program")
    parameters: dict[str, Any] = Field(
        default_factory=dict, description="values of the program's parameters (its root skill's)"
    )
    webhook_url: AnyHttpUrl | None = Field(
        None, description="POSTed {job, quality} when the job ends (retried with backoff)"
    )

    def request_hash(self) -> str:
        """Of the request as validated (key order and number formatting do not matter)."""
        text = json.dumps(self.model_dump(mode="json"), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()


class JobOut(BaseModel):
    id: str
    idempotency_key: str
    program_name: str
    parameters: dict[str, Any]
    webhook_url: str | None
    status: JobStatus
    reason: str
    run_id: str | None = Field(description="the job's run, once started")
    cancel_requested: bool
    webhook_state: WebhookState | None
    webhook_attempts: int
    position: int | None = Field(description="place in the queue (0: next), while queued")
    created_at: float = Field(description="wall clock [s since epoch]")
    started_at: float | None = Field(description="wall clock [s since epoch]")
    ended_at: float | None = Field(description="wall clock [s since epoch]")

    @staticmethod
    def of(job: Job, position: int | None = None) -> JobOut:
        return JobOut(
            id=job.id, idempotency_key=job.idempotency_key, program_name=job.program_name,
            parameters=job.parameters, webhook_url=job.webhook_url, status=job.status,
            reason=job.reason, run_id=job.run_id, cancel_requested=job.cancel_requested,
            webhook_state=job.webhook_state, webhook_attempts=job.webhook_attempts,
            position=position, created_at=job.created_at, started_at=job.started_at,
            ended_at=job.ended_at,
        )  # fmt: skip


class JobDispatcher:
    def __init__(
        self, jobs: JobStore, quality: QualityStore, cell: CellControl,
        programs: ProgramCatalog, skills: SkillCatalog,
    ) -> None:  # fmt: skip
        self.jobs = jobs
        self.quality = quality
        self.cell = cell
        self.programs = programs
        self.skills = skills
        self.webhooks = WebhookSender(jobs, self.webhook_payload)

    def webhook_payload(self, job: Job) -> dict[str, Any]:
        quality = self.quality.get(job.run_id) if job.run_id is not None else None
        return {"job": JobOut.of(job).model_dump(mode="json"), "quality": quality}

    def check(self, services: Services, body: JobCreate) -> None:
        """ProgramError (at ``program_name`` or ``parameters.<name>``) if the job could not
        start on the cell as it is."""
        program = self.programs.instantiate(body.program_name, body.parameters, self.skills.library)
        try:
            self.cell.check(services, program)
        except ProgramError as exc:
            raise blame_parameter(exc, body.parameters) from exc

    def position(self, job: Job) -> int | None:
        if job.status is not JobStatus.QUEUED:
            return None
        return self.jobs.queued_before(job)

    def dispatch(self, services: Services) -> None:
        """Start the oldest queued job if the cell has no open run (records thread)."""
        with self.cell.lock:
            job = self.jobs.next_queued()  # first: asking the cell is a call to its process
            if job is None or self.cell.busy(services) is not None:
                return
            try:
                program = self.programs.instantiate(
                    job.program_name, job.parameters, self.skills.library
                )
                record = self.cell.submit(services, program, job.program_name)
            except ProgramError as exc:  # the program changed since the job was queued
                self._end(job.id, JobStatus.FAILED, f"cannot start: {exc}")
                return
            if not self.jobs.start(job.id, record.id):  # cancelled meanwhile
                services.runtime.stop(record.id, "job cancelled")

    def run_finished(self, run: StoredRun) -> None:
        job = self.jobs.by_run(run.record.id)
        if job is None or job.status.final:
            return
        status = _OUTCOME.get(run.record.status, JobStatus.FAILED)
        self._end(job.id, status, run.record.reason)

    def cancel(self, services: Services, job_id: str) -> Job:
        """Cancel a queued job at once or stop a running job's run (the job is cancelled when
        the run has stopped). UnknownNameError, RuntimeStateError for an ended job."""
        job = self._get(job_id)
        if job.status is JobStatus.QUEUED and self.jobs.cancel_queued(job_id, "cancelled"):
            self.webhooks.enqueue(job_id)
            return self._get(job_id)
        job = self._get(job_id)
        if job.status is JobStatus.RUNNING and job.run_id is not None:
            self.jobs.request_cancel(job_id)
            with contextlib.suppress(RuntimeStateError):  # it ended just now: that stands
                services.runtime.stop(job.run_id, "job cancelled")
            return self._get(job_id)
        raise RuntimeStateError(f"job {job_id} has already ended ({job.status.value})")

    def _get(self, job_id: str) -> Job:
        job = self.jobs.get(job_id)
        if job is None:
            raise UnknownNameError("job", job_id, [j.id for j in self.jobs.in_order(limit=20)])
        return job

    def _end(self, job_id: str, status: JobStatus, reason: str) -> None:
        self.jobs.finish(job_id, status, reason)
        self.webhooks.enqueue(job_id)
