"""Completion webhooks of MES jobs: POSTed by their own thread, retried with exponential
backoff, the delivery state kept with the job (so a restart resumes pending deliveries)."""

from __future__ import annotations

import logging
import queue
import threading
from collections.abc import Callable
from typing import Any

import httpx

from server.store.jobs import Job, JobStore, WebhookState

log = logging.getLogger(__name__)


class WebhookSender:
    def __init__(
        self,
        jobs: JobStore,
        payload: Callable[[Job], dict[str, Any]],
        attempts: int = 5,
        first_delay: float = 0.5,
        timeout: float = 5.0,
    ) -> None:
        """attempts: POSTs per job at most; first_delay: wait before the 2nd [s], doubling
        after each failure; timeout: per POST [s]."""
        if attempts < 1 or first_delay < 0.0 or timeout <= 0.0:
            raise ValueError(f"need attempts >= 1, delay >= 0, timeout > 0; got {attempts}, "
                             f"{first_delay}, {timeout}")  # fmt: skip
        self.jobs = jobs
        self.payload = payload
        self.attempts = attempts
        self.first_delay = first_delay
        self.timeout = timeout
        self._queue: queue.SimpleQueue[str] = queue.SimpleQueue()
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="taskbench-webhooks", daemon=True)

    def start(self) -> None:
        for job in self.jobs.pending_webhooks():  # left over from before a restart
            self._queue.put(job.id)
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        self._queue.put("")
        if self._thread.is_alive():
            self._thread.join(self.timeout + 1.0)

    def enqueue(self, job_id: str) -> None:
        self._queue.put(job_id)

    def _run(self) -> None:
        with httpx.Client(timeout=self.timeout) as client:
            while not self._stop.is_set():
                job_id = self._queue.get()
                job = self.jobs.get(job_id) if job_id else None
                if job is None or job.webhook_url is None:
                    continue
                try:
                    self._deliver(client, job, job.webhook_url)
                except Exception:  # a bad payload must not end the sender
                    log.exception("webhook of job %s failed", job.id)

    def delays(self) -> list[float]:
        """The waits after each failed attempt but the last [s]: doubling."""
        return [self.first_delay * 2.0**k for k in range(self.attempts - 1)]

    def _deliver(self, client: httpx.Client, job: Job, url: str) -> None:
        body = self.payload(job)
        delays = [*self.delays(), 0.0]
        for attempt, delay in enumerate(delays, start=1):
            try:
                response = client.post(url, json=body)
                if response.is_success:
                    self.jobs.set_webhook(job.id, WebhookState.DELIVERED, attempt)
                    return
                problem = f"HTTP {response.status_code}"
            except httpx.HTTPError as exc:
                problem = str(exc) or type(exc).__name__
            log.warning("webhook of job %s, attempt %d: %s", job.id, attempt, problem)
            last = attempt == self.attempts
            self.jobs.set_webhook(job.id, WebhookState.FAILED if last else WebhookState.PENDING,
                                  attempt)  # fmt: skip
            if last or self._stop.wait(delay):
                return
