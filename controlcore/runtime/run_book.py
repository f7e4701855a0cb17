"""The run records of a runtime: the control tick changes them, readers on any thread get
copies. The lock is held only to copy or change one record; at most ``MAX_RUNS`` are kept,
the oldest finished ones are dropped first."""

from __future__ import annotations

import dataclasses
import threading
from typing import Any

from controlcore.errors import RuntimeStateError, UnknownNameError
from controlcore.runtime.run import RunRecord

MAX_RUNS = 1000  # run records kept in memory


class RunBook:
    def __init__(self) -> None:
        self._lock = threading.Lock()
        self._runs: dict[str, RunRecord] = {}

    def add(self, record: RunRecord) -> None:
        with self._lock:
            self._runs[record.id] = record

    def copy(self, run_id: str) -> RunRecord:
        """A copy of the record (any thread); UnknownNameError naming recent ids."""
        with self._lock:
            return dataclasses.replace(self._get(run_id))

    def copies(self) -> list[RunRecord]:
        with self._lock:
            return [dataclasses.replace(r) for r in self._runs.values()]

    def live(self, run_id: str) -> RunRecord:
        """The record itself: only the control thread changes it, through :meth:`change`."""
        with self._lock:
            return self._get(run_id)

    def ensure_open(self, run_id: str) -> None:
        """RuntimeStateError if the run has already ended (UnknownNameError if unknown)."""
        with self._lock:
            record = self._get(run_id)
            if record.status.final:
                raise RuntimeStateError(f"run {run_id} has already ended ({record.status.value})")

    def change(self, record: RunRecord, **fields: Any) -> None:
        """Set ``fields`` of ``record`` together, so no reader sees half of them (control
        thread); a record that reaches a final state may let the oldest finished ones go."""
        with self._lock:
            for name, value in fields.items():
                setattr(record, name, value)
            if record.status.final:
                self._forget_old()

    def _get(self, run_id: str) -> RunRecord:
        record = self._runs.get(run_id)
        if record is None:
            raise UnknownNameError("run", run_id, list(self._runs)[-20:])
        return record

    def _forget_old(self) -> None:
        excess = len(self._runs) - MAX_RUNS
        if excess > 0:
            for run_id in [rid for rid, r in self._runs.items() if r.status.final][:excess]:
                del self._runs[run_id]
