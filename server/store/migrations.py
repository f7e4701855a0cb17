"""The database schema as ordered migrations: version N turns a version N-1 database into N.

Append a migration to change the schema; never edit one that has shipped.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Migration:
    version: int
    description: str
    statements: tuple[str, ...]


_DOCUMENT_TABLE = """CREATE TABLE {table} (
    name TEXT PRIMARY KEY,
    document TEXT NOT NULL,
    revision INTEGER NOT NULL,
    created_at REAL NOT NULL,
    updated_at REAL NOT NULL
)"""

_BLOB_TABLE = """CREATE TABLE {table} (
    id TEXT PRIMARY KEY,
    robot TEXT NOT NULL,
    axis TEXT NOT NULL,
    created_at REAL NOT NULL,
    metadata TEXT NOT NULL,
    data TEXT NOT NULL
)"""

MIGRATIONS: tuple[Migration, ...] = (
    Migration(
        1,
        "programs, user skills, runs, quality records, jobs, models, controllers, cell",
        (
            _DOCUMENT_TABLE.format(table="programs"),
            _DOCUMENT_TABLE.format(table="skill_prototypes"),
            """CREATE TABLE runs (
                id TEXT PRIMARY KEY,
                seq INTEGER NOT NULL,
                program_name TEXT,
                program TEXT NOT NULL,
                robot TEXT NOT NULL,
                status TEXT NOT NULL,
                reason TEXT NOT NULL,
                created_at REAL NOT NULL,
                started_at REAL,
                ended_at REAL,
                position_error REAL,
                orientation_error REAL,
                events TEXT NOT NULL,
                force_events TEXT NOT NULL
            )""",
            "CREATE INDEX runs_by_seq ON runs (seq)",
            "CREATE INDEX runs_by_status ON runs (status)",
            """CREATE TABLE quality_records (
                run_id TEXT PRIMARY KEY REFERENCES runs (id),
                record TEXT NOT NULL,
                created_at REAL NOT NULL
            )""",
            """CREATE TABLE jobs (
                seq INTEGER PRIMARY KEY AUTOINCREMENT,
                id TEXT UNIQUE NOT NULL,
                idempotency_key TEXT UNIQUE NOT NULL,
                request_hash TEXT NOT NULL,
                program_name TEXT NOT NULL,
                parameters TEXT NOT NULL,
                webhook_url TEXT,
                status TEXT NOT NULL,
                reason TEXT NOT NULL,
                run_id TEXT,
                cancel_requested INTEGER NOT NULL,
                webhook_state TEXT,
                webhook_attempts INTEGER NOT NULL,
                created_at REAL NOT NULL,
                started_at REAL,
                ended_at REAL
            )""",
            "CREATE INDEX jobs_by_status ON jobs (status, seq)",
            _BLOB_TABLE.format(table="identified_models"),
            _BLOB_TABLE.format(table="synthesized_controllers"),
            """CREATE TABLE cell_config (
                id INTEGER PRIMARY KEY CHECK (id = 1),
                config TEXT NOT NULL,
                updated_at REAL NOT NULL
            )""",
        ),
    ),
)
