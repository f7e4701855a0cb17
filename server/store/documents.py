"""Named JSON documents with a revision: the stored programs and the user skill prototypes."""

from __future__ import annotations

import json
import sqlite3
import time
from dataclasses import dataclass
from typing import Any, Literal

from controlcore.errors import TaskbenchError
from server.store.database import Database


class DuplicateError(TaskbenchError):
    """A document of that name exists already."""


@dataclass(frozen=True)
class StoredDocument:
    name: str
    document: dict[str, Any]
    revision: int  # 1 when created, +1 on every replacement
    created_at: float  # wall clock [s since epoch]
    updated_at: float


def _row(row: sqlite3.Row) -> StoredDocument:
    return StoredDocument(
        row["name"], json.loads(row["document"]), row["revision"], row["created_at"],
        row["updated_at"],
    )  # fmt: skip


class NamedDocuments:
    """One table of named documents (``programs`` or ``skill_prototypes``)."""

    def __init__(self, db: Database, table: Literal["programs", "skill_prototypes"]) -> None:
        self.db = db
        self.table = table

    def items(self) -> list[StoredDocument]:
        return [_row(r) for r in self.db.all(f"SELECT * FROM {self.table} ORDER BY name")]

    def get(self, name: str) -> StoredDocument | None:
        row = self.db.one(f"SELECT * FROM {self.table} WHERE name = ?", (name,))
        return _row(row) if row is not None else None

    def create(self, name: str, document: dict[str, Any]) -> StoredDocument:
        """Insert ``document``; DuplicateError if ``name`` exists."""
        now = time.time()
        try:
            self.db.execute(
                f"INSERT INTO {self.table} (name, document, revision, created_at, updated_at) "
                "VALUES (?, ?, 1, ?, ?)",
                (name, json.dumps(document), now, now),
            )
        except sqlite3.IntegrityError as exc:
            raise DuplicateError(f"{name!r} exists already") from exc
        return StoredDocument(name, document, 1, now, now)

    def replace(self, name: str, document: dict[str, Any]) -> tuple[StoredDocument, bool]:
        """Insert or replace ``document`` (the revision counts up); True if it was created."""
        now = time.time()
        with self.db.transaction() as conn:
            old = conn.execute(
                f"SELECT revision, created_at FROM {self.table} WHERE name = ?", (name,)
            ).fetchone()
            revision = 1 if old is None else old["revision"] + 1
            created_at = now if old is None else old["created_at"]
            conn.execute(
                f"INSERT OR REPLACE INTO {self.table} "
                "(name, document, revision, created_at, updated_at) VALUES (?, ?, ?, ?, ?)",
                (name, json.dumps(document), revision, created_at, now),
            )
        return StoredDocument(name, document, revision, created_at, now), old is None

    def delete(self, name: str) -> bool:
        """Remove ``name``; False if there was no such document."""
        return self.db.execute(f"DELETE FROM {self.table} WHERE name = ?", (name,)) > 0
