"""All tables of the data directory's database, behind one object."""

from __future__ import annotations

from pathlib import Path

from server.store.artifacts import ArtifactStore
from server.store.cell import CellConfigStore
from server.store.database import Database
from server.store.documents import NamedDocuments
from server.store.jobs import JobStore
from server.store.quality import QualityStore
from server.store.runs import RunStore


class Store:
    def __init__(self, db: Database) -> None:
        self.db = db
        self.programs = NamedDocuments(db, "programs")
        self.skills = NamedDocuments(db, "skill_prototypes")
        self.runs = RunStore(db)
        self.quality = QualityStore(db)
        self.jobs = JobStore(db)
        self.models = ArtifactStore(db, "identified_models")
        self.controllers = ArtifactStore(db, "synthesized_controllers")
        self.cell = CellConfigStore(db)

    @staticmethod
    def open(data_dir: Path) -> Store:
        """The database in ``data_dir`` (created and migrated as needed); StoreError if it
        cannot be used."""
        return Store(Database.in_directory(data_dir))

    def close(self) -> None:
        self.db.close()
