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
        runs = store.runs.interrupt_unfinished(
            "interrupted: the server stopped while the run was queued or running"
        )
        jobs = store.jobs.interrupt_running("interrupted: the server stopped during the run")
        if runs or jobs:
            log.warning("marked %d runs and %d jobs as interrupted", len(runs), len(jobs))
        for run_id in runs:  # their quality record: failed, without a recording
            stored = store.runs.get(run_id)
            if stored is not None:
                quality = assess(stored.record, stored.program_name, None)
                store.quality.put(run_id, quality.model_dump(mode="json"))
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
        """After the control loop has stopped: runs still open are marked interrupted."""
        self.keeper.stop()
        self.jobs.webhooks.stop()
        self.recorder.close()
        self.store.runs.interrupt_unfinished("interrupted: the server shut down")
        for job_id in self.store.jobs.interrupt_running("interrupted: the server shut down"):
            log.info("job %s interrupted by the shutdown", job_id)
        self.store.close()
