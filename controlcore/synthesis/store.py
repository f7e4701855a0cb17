"""Storage of synthesis results behind a small interface; JSON files in a directory for now."""

from __future__ import annotations

import json
import os
import re
import uuid
from pathlib import Path
from typing import Protocol

from controlcore.errors import UnknownNameError
from controlcore.synthesis.result import SynthesisResult

_ID = re.compile(r"^[A-Za-z0-9_.-]{1,100}$")


class ControllerStore(Protocol):
    def save(self, result: SynthesisResult, controller_id: str | None = None) -> str: ...

    def load(self, controller_id: str) -> SynthesisResult: ...

    def list(self) -> list[str]: ...


class JsonControllerStore:
    """One ``<id>.json`` per result in ``directory`` (created if missing); writes are atomic
    (temporary file, then rename)."""

    def __init__(self, directory: str | Path) -> None:
        self.directory = Path(directory)
        self.directory.mkdir(parents=True, exist_ok=True)

    def _path(self, controller_id: str) -> Path:
        if not _ID.match(controller_id):
            raise ValueError(
                f"controller id {controller_id!r} must be 1-100 letters, digits, '_', '.', '-'"
            )
        return self.directory / f"{controller_id}.json"

    def save(self, result: SynthesisResult, controller_id: str | None = None) -> str:
        cid = controller_id or uuid.uuid4().hex
        path = self._path(cid)
        tmp = path.with_suffix(".json.tmp")
        tmp.write_text(json.dumps(result.to_dict()))
        os.replace(tmp, path)
        return cid

    def load(self, controller_id: str) -> SynthesisResult:
        path = self._path(controller_id)
        if not path.exists():
            raise UnknownNameError("controller", controller_id, self.list())
        return SynthesisResult.from_dict(json.loads(path.read_text()))

    def list(self) -> list[str]:
        return sorted(p.stem for p in self.directory.glob("*.json"))
