"""The server's data side, built in the lifespan: the database, the library and programs,
the run journal, the recorder, the job queue and the threads that keep them."""

from __future__ import annotations

import logging
from dataclasses import dataclass

from pydantic import ValidationError

from controlcore.skills.prototypes import SkillLibrary
from server.catalog.programs import ProgramCatalog, load_builtin_programs
from server.catalog.skills import SkillCatalog
from server.cell import CellConfig, CellControl, startup_config
from server.jobs import JobDispatcher
from server.journal import RunJournal
from server.quality import assess
from server.recording.recorder import Recorder
from server.records import RecordKeeper
from server.services import Services
from server.settings import Settings
from server.store.store import Store

log = logging.getLogger(__name__)

RECORDINGS = "recordings"  # folder of the data directory


@dataclass
class DataServices:
    store: Store
    skills: SkillCatalog
    programs: ProgramCatalog
    journal: RunJournal
    cell: CellControl
    recorder: Recorder
    jobs: JobDispatcher
    keeper: RecordKeeper

    @staticmethod
    def open(settings: Settings) -> DataServices:
        """Open the database (StoreError if it cannot be used) and mark what a previous
        process left open as interrupted."""
        store = Store.open(settings.data_dir)
        runs, jobs = interrupt(
            store, "interrupted: the server stopped while the run was queued or running",
            "interrupted: the server stopped during the run",
        )  # fmt: skip
        if runs or jobs:
            log.warning("marked %d runs and %d jobs as interrupted", len(runs), len(jobs))
        skills = SkillCatalog(SkillLibrary.load(), store.skills)
        programs = ProgramCatalog(load_builtin_programs(), store.programs)
        skills.programs_using = programs.using
        journal = RunJournal(store.runs)
        try:
            config = startup_config(store.cell.get(), settings.robot,
                                    "robot" in settings.model_fields_set)  # fmt: skip
        except ValidationError as exc:
            log.warning("the stored cell configuration is invalid, using the defaults: %s", exc)
            config = CellConfig(robot=settings.robot)
        cell = CellControl(config, store.cell, journal, skills, settings)
        recorder = Recorder(settings.data_dir / RECORDINGS)
        dispatcher = JobDispatcher(store.jobs, store.quality, cell, programs, skills)
        keeper = RecordKeeper(journal, recorder, store.quality, dispatcher)
        return DataServices(store, skills, programs, journal, cell, recorder, dispatcher, keeper)

    def start(self, services: Services) -> None:
        self.jobs.webhooks.start()
        self.keeper.start(services)

    def stop(self) -> None:
        """At shutdown: runs and jobs still open are marked interrupted."""
        self.keeper.stop()
        self.jobs.webhooks.stop()
        self.recorder.close()
        _, jobs = interrupt(self.store, "interrupted: the server shut down",
                            "interrupted: the server shut down")  # fmt: skip
        for job_id in jobs:
            log.info("job %s interrupted by the shutdown", job_id)
        self.store.close()


def interrupt(store: Store, run_reason: str, job_reason: str) -> tuple[list[str], list[str]]:
    """Mark the open runs and running jobs as interrupted, each run with its quality record
    (failed, without a recording); their ids."""
    runs = store.runs.interrupt_unfinished(run_reason)
    jobs = store.jobs.interrupt_running(job_reason)
    for run_id in runs:
        stored = store.runs.get(run_id)
        if stored is not None:
            quality = assess(stored.record, stored.program_name, None)
            store.quality.put(run_id, quality.model_dump(mode="json"))
    return runs, jobs
