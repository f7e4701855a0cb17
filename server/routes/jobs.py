"""MES jobs: run a stored program for a part with an idempotency key, poll its status, cancel
it, fetch its quality record."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Depends, Header, HTTPException, Query, Response, status

from server.jobs import JobCreate, JobOut
from server.quality import QualityRecord
from server.routes.problems import HANDLED, http_error
from server.services import Services, get_services
from server.store.jobs import JobStatus

router = APIRouter(prefix="/jobs", tags=["jobs"])

ServicesDep = Annotated[Services, Depends(get_services)]
IdempotencyKey = Annotated[
    str,
    Header(
        min_length=1, max_length=200,
        description="the client's unique key of this request; a repeat with the same key and "
        "body returns the same job",
    ),
]  # fmt: skip


def _job(services: Services, job_id: str) -> JobOut:
    jobs = services.data.jobs
    job = jobs.jobs.get(job_id)
    if job is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND, f"no job {job_id!r}")
    return JobOut.of(job, jobs.position(job))


@router.post(
    "",
    status_code=status.HTTP_202_ACCEPTED,
    responses={
        200: {"model": JobOut, "description": "a repeat of an earlier request: the same job"},
        409: {"description": "the key was used for a different request"},
    },
)
def create_job(
    body: JobCreate, services: ServicesDep, response: Response,
    idempotency_key: IdempotencyKey,
) -> JobOut:  # fmt: skip
    """Queue a run of a stored program (202). The program and parameters are checked now
    (422 naming the field). A repeat with the same ``Idempotency-Key`` and the same body
    returns the job as it is now (200); the same key with another body is a 409."""
    jobs = services.data.jobs
    digest = body.request_hash()
    existing = jobs.jobs.by_key(idempotency_key)
    if existing is None:
        try:
            jobs.check(services, body)
        except HANDLED as exc:
            raise http_error(exc) from exc
        url = str(body.webhook_url) if body.webhook_url is not None else None
        job, created = jobs.jobs.create(idempotency_key, digest, body.program_name,
                                        body.parameters, url)  # fmt: skip
        if created:
            return JobOut.of(job, jobs.position(job))
        existing = job  # the same key came in concurrently
    if existing.request_hash != digest:
        raise HTTPException(status.HTTP_409_CONFLICT, f"Idempotency-Key {idempotency_key!r} "
                            f"was used for another request (job {existing.id})")  # fmt: skip
    response.status_code = status.HTTP_200_OK
    return JobOut.of(existing, jobs.position(existing))


@router.get("")
def list_jobs(
    services: ServicesDep,
    job_status: Annotated[JobStatus | None, Query(alias="status")] = None,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
) -> list[JobOut]:
    """Jobs in queue order (oldest first)."""
    jobs = services.data.jobs
    listed = jobs.jobs.in_order(job_status, limit)
    queued = [j.id for j in listed if j.status is JobStatus.QUEUED]
    return [JobOut.of(j, queued.index(j.id) if j.id in queued else None) for j in listed]


@router.get("/{job_id}")
def get_job(job_id: str, services: ServicesDep) -> JobOut:
    """Status, run id, queue position and webhook delivery of a job."""
    return _job(services, job_id)


@router.post("/{job_id}/cancel", responses={409: {"description": "the job has ended"}})
def cancel_job(job_id: str, services: ServicesDep) -> JobOut:
    """A queued job is cancelled at once; a running job's run is stopped (the job shows
    ``cancel_requested`` and becomes cancelled at the next tick). 409 for an ended job."""
    _job(services, job_id)
    try:
        job = services.data.jobs.cancel(services, job_id)
    except HANDLED as exc:
        raise http_error(exc) from exc
    return JobOut.of(job, None)


@router.get("/{job_id}/result")
def job_result(job_id: str, services: ServicesDep) -> QualityRecord:
    """The quality record of the job's run; 409 until the job has ended (or when it ended
    without a run)."""
    job = _job(services, job_id)
    quality = services.data.store.quality.get(job.run_id) if job.run_id is not None else None
    if not job.status.final or quality is None:
        raise HTTPException(status.HTTP_409_CONFLICT, f"job {job_id} is {job.status.value}; "
                            "no quality record" + ("" if job.status.final else " yet"))  # fmt: skip
    return QualityRecord.model_validate(quality)
