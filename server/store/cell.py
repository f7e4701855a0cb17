"""The cell configuration last set over the API (one row), restored at startup."""

from __future__ import annotations

import json
import time
from typing import Any

from server.store.database import Database


class CellConfigStore:
    def __init__(self, db: Database) -> None:
        self.db = db

    def get(self) -> dict[str, Any] | None:
        row = self.db.one("SELECT config FROM cell_config WHERE id = 1")
        if row is None:
            return None
        config: dict[str, Any] = json.loads(row["config"])
        return config

    def put(self, config: dict[str, Any]) -> None:
        self.db.execute(
            "INSERT OR REPLACE INTO cell_config (id, config, updated_at) VALUES (1, ?, ?)",
            (json.dumps(config), time.time()),
        )
