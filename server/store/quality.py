"""Quality records (one JSON document per finished run) in the database."""

from __future__ import annotations

import json
import time
from typing import Any

from server.store.database import Database


class QualityStore:
    def __init__(self, db: Database) -> None:
        self.db = db

    def put(self, run_id: str, record: dict[str, Any]) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO quality_records (run_id, record, created_at) VALUES (?, ?, ?)",
            (run_id, json.dumps(record), time.time()),
        )

    def get(self, run_id: str) -> dict[str, Any] | None:
        row = self.db.one("SELECT record FROM quality_records WHERE run_id = ?", (run_id,))
        if row is None:
            return None
        record: dict[str, Any] = json.loads(row["record"])
        return record
