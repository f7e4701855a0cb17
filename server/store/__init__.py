"""Persistence: SQLite in the data directory (programs, user skills, runs, quality records,
jobs, identified models, synthesized controllers, the cell configuration)."""

from server.store.artifacts import Artifact, ArtifactStore
from server.store.database import DB_FILE, Database, StoreError
from server.store.documents import DuplicateError, NamedDocuments, StoredDocument
from server.store.jobs import Job, JobStatus, JobStore, WebhookState
from server.store.runs import RunStore, StoredRun
from server.store.store import Store

__all__ = [
    "DB_FILE", "Artifact", "ArtifactStore", "Database", "DuplicateError", "Job", "JobStatus",
    "JobStore", "NamedDocuments", "RunStore", "Store", "StoreError", "StoredDocument",
    "StoredRun", "WebhookState",
]  # fmt: skip
