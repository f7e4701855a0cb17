"""Identified models and synthesized controllers: JSON blobs keyed by id, with the robot and
axis they belong to.

Identification and synthesis write here; the store does not interpret ``data``::

    models = ArtifactStore(db, "identified_models")
    stored = models.put("ur5", "z", model_as_dict, metadata={"program": "excite z"})
    models.get(stored.id).data
"""

from __future__ import annotations

import json
import sqlite3
import time
import uuid
from dataclasses import dataclass, field
from typing import Any, Literal

from controlcore.errors import UnknownNameError
from server.store.database import Database

ArtifactTable = Literal["identified_models", "synthesized_controllers"]


@dataclass(frozen=True)
class Artifact:
    id: str
    robot: str  # robot profile name
    axis: str  # the task axis it was identified or synthesized for, e.g. "z"
    created_at: float  # wall clock [s since epoch]
    data: dict[str, Any]
    metadata: dict[str, Any] = field(default_factory=dict)  # free-form: source run, model id ...


def _row(row: sqlite3.Row) -> Artifact:
    return Artifact(row["id"], row["robot"], row["axis"], row["created_at"],
                    json.loads(row["data"]), json.loads(row["metadata"]))  # fmt: skip


class ArtifactStore:
    def __init__(self, db: Database, table: ArtifactTable) -> None:
        self.db = db
        self.table = table
        self.kind = "identified model" if table == "identified_models" else "controller"

    def put(
        self,
        robot: str,
        axis: str,
        data: dict[str, Any],
        metadata: dict[str, Any] | None = None,
        artifact_id: str | None = None,
    ) -> Artifact:
        """Store ``data`` (JSON-serializable) under a new id (or ``artifact_id``, replacing)."""
        artifact = Artifact(
            artifact_id or uuid.uuid4().hex[:12], robot, axis, time.time(), data, metadata or {}
        )
        self.db.execute(
            f"INSERT OR REPLACE INTO {self.table} (id, robot, axis, created_at, metadata, data) "
            "VALUES (?, ?, ?, ?, ?, ?)",
            (artifact.id, robot, axis, artifact.created_at, json.dumps(artifact.metadata),
             json.dumps(data)),
        )  # fmt: skip
        return artifact

    def get(self, artifact_id: str) -> Artifact:
        """UnknownNameError if there is no such id."""
        row = self.db.one(f"SELECT * FROM {self.table} WHERE id = ?", (artifact_id,))
        if row is None:
            known = [a.id for a in self.find(limit=20)]
            raise UnknownNameError(self.kind, artifact_id, known)
        return _row(row)

    def find(
        self, robot: str | None = None, axis: str | None = None, limit: int = 100
    ) -> list[Artifact]:
        """Newest first, optionally only those of ``robot`` and ``axis``."""
        where, params = [], []
        for column, value in (("robot", robot), ("axis", axis)):
            if value is not None:
                where.append(f"{column} = ?")
                params.append(value)
        clause = f"WHERE {' AND '.join(where)}" if where else ""
        rows = self.db.all(
            f"SELECT * FROM {self.table} {clause} ORDER BY created_at DESC LIMIT ?",
            (*params, limit),
        )
        return [_row(r) for r in rows]

    def delete(self, artifact_id: str) -> bool:
        return self.db.execute(f"DELETE FROM {self.table} WHERE id = ?", (artifact_id,)) > 0
