"""The records thread: reads telemetry into recordings, writes run status changes, assesses
finished runs and starts queued jobs, every ``period`` of wall clock. It never blocks the
control loop: it reads the shared telemetry ring and makes short calls to the control
process."""

from __future__ import annotations

import logging
import threading

from server.jobs import JobDispatcher
from server.journal import RunJournal
from server.quality import assess
from server.recording.recorder import Recorder
from server.services import Services
from server.store.quality import QualityStore
from server.store.runs import StoredRun

log = logging.getLogger(__name__)


class RecordKeeper:
    def __init__(
        self, journal: RunJournal, recorder: Recorder, quality: QualityStore,
        jobs: JobDispatcher, period: float = 0.02,
    ) -> None:  # fmt: skip
        self.journal = journal
        self.recorder = recorder
        self.quality = quality
        self.jobs = jobs
        self.period = period
        self._stop = threading.Event()
        self._thread: threading.Thread | None = None

    def start(self, services: Services) -> None:
        self._thread = threading.Thread(
            target=self._run, args=(services,), name="taskbench-records", daemon=True
        )
        self._thread.start()

    def stop(self) -> None:
        self._stop.set()
        if self._thread is not None and self._thread.is_alive():
            self._thread.join(5.0)

    def _run(self, services: Services) -> None:
        while not self._stop.wait(self.period):
            try:
                self.tick(services)
            except Exception:  # keep recording; the next tick retries
                log.exception("records tick failed")

    def tick(self, services: Services) -> None:
        runtime = services.runtime
        if not services.loop.running:  # the control process ended: its runs cannot go on
            ended = self.journal.interrupt_open("the control process ended")
            if ended:
                log.error("the control process has ended; %d open runs interrupted", len(ended))
            for run in ended:
                self._close(services, run)
            return
        self.recorder.poll(runtime)
        transitions = self.journal.poll(runtime)
        for run in transitions.finished:
            self._close(services, run)
        for record in transitions.started:
            if record.started_at is not None:
                self.recorder.begin(record.id, record.started_at)
        self.jobs.dispatch(services)

    def _close(self, services: Services, run: StoredRun) -> None:
        try:
            recording = self.recorder.finish(services.runtime, run.record)
        except Exception:  # the run's record and quality are kept without the recording
            log.exception("recording of run %s failed", run.record.id)
            recording = None
        quality = assess(run.record, run.program_name, recording)
        self.quality.put(run.record.id, quality.model_dump(mode="json"))
        self.jobs.run_finished(run)
