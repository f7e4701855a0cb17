"""Run records in the database: written at submission and on every status change."""

from __future__ import annotations

import json
import sqlite3
from dataclasses import dataclass

from controlcore.runtime.run import RunRecord, RunStatus
from server.store.database import Database


@dataclass(frozen=True)
class StoredRun:
    record: RunRecord
    program_name: str | None  # the stored program it ran, None for an inline program


def _row(row: sqlite3.Row) -> StoredRun:
    record = RunRecord(
        id=row["id"],
        program=json.loads(row["program"]),
        robot=row["robot"],
        status=RunStatus(row["status"]),
        created_at=row["created_at"],
        started_at=row["started_at"],
        ended_at=row["ended_at"],
        reason=row["reason"],
        position_error=row["position_error"],
        orientation_error=row["orientation_error"],
        events=json.loads(row["events"]),
        force_events=json.loads(row["force_events"]),
    )
    return StoredRun(record, row["program_name"])


_FIELDS = (
    "status", "reason", "started_at", "ended_at", "position_error", "orientation_error",
    "events", "force_events",
)  # fmt: skip


def _values(record: RunRecord) -> tuple[object, ...]:
    return (
        record.status.value, record.reason, record.started_at, record.ended_at,
        record.position_error, record.orientation_error, json.dumps(record.events),
        json.dumps(record.force_events),
    )  # fmt: skip


class RunStore:
    def __init__(self, db: Database) -> None:
        self.db = db

    def insert(self, record: RunRecord, program_name: str | None) -> None:
        columns = ", ".join(
            ("id", "seq", "program_name", "program", "robot", "created_at", *_FIELDS)
        )
        marks = ", ".join("?" * (4 + len(_FIELDS)))
        self.db.execute(
            f"INSERT INTO runs ({columns}) VALUES "
            f"(?, (SELECT COALESCE(MAX(seq), 0) + 1 FROM runs), {marks})",
            (record.id, program_name, json.dumps(record.program), record.robot,
             record.created_at, *_values(record)),
        )  # fmt: skip

    def update(self, record: RunRecord) -> None:
        """Write the state of ``record`` (status, times, reason, errors, events)."""
        assignments = ", ".join(f"{f} = ?" for f in _FIELDS)
        self.db.execute(
            f"UPDATE runs SET {assignments} WHERE id = ?", (*_values(record), record.id)
        )

    def get(self, run_id: str) -> StoredRun | None:
        row = self.db.one("SELECT * FROM runs WHERE id = ?", (run_id,))
        return _row(row) if row is not None else None

    def newest(self, limit: int = 100, status: RunStatus | None = None) -> list[StoredRun]:
        """The newest ``limit`` runs, newest first (only those with ``status`` if given)."""
        where = "WHERE status = ?" if status is not None else ""
        params: tuple[object, ...] = (status.value,) if status is not None else ()
        rows = self.db.all(
            f"SELECT * FROM runs {where} ORDER BY seq DESC LIMIT ?", (*params, limit)
        )
        return [_row(r) for r in rows]

    def interrupt_unfinished(self, reason: str) -> list[str]:
        """Mark every queued or running run as interrupted with ``reason`` (at startup: their
        process ended); returns their ids."""
        with self.db.transaction() as conn:
            rows = conn.execute(
                "SELECT id FROM runs WHERE status IN ('queued', 'running') ORDER BY seq"
            )
            ids = [r["id"] for r in rows]
            conn.execute(
                "UPDATE runs SET status = 'interrupted', reason = ? "
                "WHERE status IN ('queued', 'running')",
                (reason,),
            )
        return ids
