"""MES jobs: a stored program to run with parameters, queued first in, first out, keyed by the
client's idempotency key."""

from __future__ import annotations

import enum
import json
import sqlite3
import time
import uuid
from dataclasses import dataclass
from typing import Any

from server.store.database import Database


class JobStatus(enum.StrEnum):
    QUEUED = "queued"
    RUNNING = "running"
    SUCCEEDED = "succeeded"
    FAILED = "failed"
    CANCELLED = "cancelled"
    INTERRUPTED = "interrupted"  # the process ended while its run was running

    @property
    def final(self) -> bool:
        return self is not JobStatus.QUEUED and self is not JobStatus.RUNNING


class WebhookState(enum.StrEnum):
    PENDING = "pending"
    DELIVERED = "delivered"
    FAILED = "failed"  # every attempt failed


@dataclass(frozen=True)
class Job:
    id: str
    seq: int  # queue order
    idempotency_key: str
    request_hash: str  # of the request body, to tell a repeat from a different request
    program_name: str
    parameters: dict[str, Any]
    webhook_url: str | None
    status: JobStatus
    reason: str
    run_id: str | None
    cancel_requested: bool
    webhook_state: WebhookState | None
    webhook_attempts: int
    created_at: float  # wall clock [s since epoch]
    started_at: float | None
    ended_at: float | None


def _row(row: sqlite3.Row) -> Job:
    return Job(
        id=row["id"],
        seq=row["seq"],
        idempotency_key=row["idempotency_key"],
        request_hash=row["request_hash"],
        program_name=row["program_name"],
        parameters=json.loads(row["parameters"]),
        webhook_url=row["webhook_url"],
        status=JobStatus(row["status"]),
        reason=row["reason"],
        run_id=row["run_id"],
        cancel_requested=bool(row["cancel_requested"]),
        webhook_state=WebhookState(row["webhook_state"]) if row["webhook_state"] else None,
        webhook_attempts=row["webhook_attempts"],
        created_at=row["created_at"],
        started_at=row["started_at"],
        ended_at=row["ended_at"],
    )


class JobStore:
    def __init__(self, db: Database) -> None:
        self.db = db

    def create(
        self,
        idempotency_key: str,
        request_hash: str,
        program_name: str,
        parameters: dict[str, Any],
        webhook_url: str | None,
    ) -> tuple[Job, bool]:
        """Queue a new job, or return the one stored under ``idempotency_key`` (whatever its
        request); True if it was created now."""
        with self.db.transaction() as conn:
            old = conn.execute(
                "SELECT * FROM jobs WHERE idempotency_key = ?", (idempotency_key,)
            ).fetchone()
            if old is not None:
                return _row(old), False
            conn.execute(
                "INSERT INTO jobs (id, idempotency_key, request_hash, program_name, parameters, "
                "webhook_url, status, reason, cancel_requested, webhook_attempts, created_at) "
                "VALUES (?, ?, ?, ?, ?, ?, 'queued', '', 0, 0, ?)",
                (uuid.uuid4().hex[:12], idempotency_key, request_hash, program_name,
                 json.dumps(parameters), webhook_url, time.time()),
            )  # fmt: skip
            new = conn.execute(
                "SELECT * FROM jobs WHERE idempotency_key = ?", (idempotency_key,)
            ).fetchone()
        return _row(new), True

    def get(self, job_id: str) -> Job | None:
        row = self.db.one("SELECT * FROM jobs WHERE id = ?", (job_id,))
        return _row(row) if row is not None else None

    def in_order(self, status: JobStatus | None = None, limit: int = 100) -> list[Job]:
        """Oldest first (the queue's order)."""
        where = "WHERE status = ?" if status is not None else ""
        params: tuple[object, ...] = (status.value,) if status is not None else ()
        rows = self.db.all(f"SELECT * FROM jobs {where} ORDER BY seq LIMIT ?", (*params, limit))
        return [_row(r) for r in rows]

    def by_key(self, idempotency_key: str) -> Job | None:
        row = self.db.one("SELECT * FROM jobs WHERE idempotency_key = ?", (idempotency_key,))
        return _row(row) if row is not None else None

    def by_run(self, run_id: str) -> Job | None:
        row = self.db.one("SELECT * FROM jobs WHERE run_id = ?", (run_id,))
        return _row(row) if row is not None else None

    def queued_before(self, job: Job) -> int:
        """How many queued jobs come before ``job``."""
        row = self.db.one(
            "SELECT COUNT(*) AS n FROM jobs WHERE status = 'queued' AND seq < ?", (job.seq,)
        )
        return int(row["n"]) if row is not None else 0

    def next_queued(self) -> Job | None:
        row = self.db.one("SELECT * FROM jobs WHERE status = 'queued' ORDER BY seq LIMIT 1")
        return _row(row) if row is not None else None

    def running(self) -> list[Job]:
        return self.in_order(JobStatus.RUNNING)

    def start(self, job_id: str, run_id: str) -> bool:
        """queued -> running with ``run_id``; False if the job was no longer queued."""
        return self.db.execute(
            "UPDATE jobs SET status = 'running', run_id = ?, started_at = ? "
            "WHERE id = ? AND status = 'queued'",
            (run_id, time.time(), job_id),
        ) > 0  # fmt: skip

    def finish(self, job_id: str, status: JobStatus, reason: str) -> None:
        """Set a final status; a job with a webhook gets its delivery pending."""
        self.db.execute(
            "UPDATE jobs SET status = ?, reason = ?, ended_at = ?, webhook_state = "
            "CASE WHEN webhook_url IS NULL THEN NULL ELSE 'pending' END WHERE id = ?",
            (status.value, reason, time.time(), job_id),
        )

    def cancel_queued(self, job_id: str, reason: str) -> bool:
        """queued -> cancelled at once; False if the job was not queued."""
        if self.db.execute(
            "UPDATE jobs SET cancel_requested = 1 WHERE id = ? AND status = 'queued'", (job_id,)
        ) == 0:  # fmt: skip
            return False
        self.finish(job_id, JobStatus.CANCELLED, reason)
        return True

    def request_cancel(self, job_id: str) -> None:
        self.db.execute("UPDATE jobs SET cancel_requested = 1 WHERE id = ?", (job_id,))

    def set_webhook(self, job_id: str, state: WebhookState, attempts: int) -> None:
        self.db.execute(
            "UPDATE jobs SET webhook_state = ?, webhook_attempts = ? WHERE id = ?",
            (state.value, attempts, job_id),
        )

    def pending_webhooks(self) -> list[Job]:
        rows = self.db.all("SELECT * FROM jobs WHERE webhook_state = 'pending' ORDER BY seq")
        return [_row(r) for r in rows]

    def interrupt_running(self, reason: str) -> list[str]:
        """Mark every running job as interrupted (at startup: its run's process ended);
        queued jobs stay queued and run after the restart. Returns the ids."""
        ids = [j.id for j in self.running()]
        for job_id in ids:
            self.finish(job_id, JobStatus.INTERRUPTED, reason)
        return ids
