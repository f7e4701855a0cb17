"""Where finished sweeps are kept: behind :class:`SweepStore`, so a database can replace the
JSON files later."""

from __future__ import annotations

import json
import os
import re
from pathlib import Path
from typing import Protocol

from controlcore.errors import UnknownNameError
from controlcore.sweep.runner import SweepResult

_ID = re.compile(r"^[A-Za-z0-9_-]{1,64}$")


class SweepStore(Protocol):
    def save(self, result: SweepResult) -> None: ...

    def load(self, sweep_id: str) -> SweepResult:
        """Raises UnknownNameError for an id it does not hold."""
        ...

    def ids(self) -> list[str]: ...


class JsonDirectoryStore:
    """One ``<id>.json`` per sweep in ``directory`` (created if missing)."""

    def __init__(self, directory: Path) -> None:
        self.directory = directory
        directory.mkdir(parents=True, exist_ok=True)

    def _path(self, sweep_id: str) -> Path:
        if not _ID.match(sweep_id):
            raise UnknownNameError("sweep", sweep_id, self.ids())
        return self.directory / f"{sweep_id}.json"

    def save(self, result: SweepResult) -> None:
        path = self._path(result.id)
        partial = path.with_suffix(".json.partial")
        partial.write_text(json.dumps(result.to_dict(), indent=1))
        os.replace(partial, path)  # readers never see half a file

    def load(self, sweep_id: str) -> SweepResult:
        path = self._path(sweep_id)
        if not path.is_file():
            raise UnknownNameError("sweep", sweep_id, self.ids())
        return SweepResult.from_dict(json.loads(path.read_text()))

    def ids(self) -> list[str]:
        return sorted(p.stem for p in self.directory.glob("*.json"))
