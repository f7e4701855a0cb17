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
        self._version = 0  # advanced by every add and change
        self._changed: dict[str, int] = {}  # run id -> version of its last add or change

    def add(self, record: RunRecord) -> None:
        with self._lock:
            self._runs[record.id] = record
            self._touch(record.id)

    def copy(self, run_id: str) -> RunRecord:
        """A copy of the record (any thread); UnknownNameError naming recent ids."""
        with self._lock:
            return dataclasses.replace(self._get(run_id))

    def copies(self) -> list[RunRecord]:
        with self._lock:
            return [dataclasses.replace(r) for r in self._runs.values()]

    def changes(self, since: int) -> tuple[int, list[RunRecord], list[str]]:
        """The version now, copies of the records added or changed after version ``since``,
        and the ids of all records kept, oldest first: a reader that keeps what it has read
        needs only this to follow the book (any thread)."""
        with self._lock:
            changed = [
                dataclasses.replace(self._runs[run_id])
                for run_id, version in self._changed.items()
                if version > since
            ]
            return self._version, changed, list(self._runs)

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
            self._touch(record.id)
            if record.status.final:
                self._forget_old()

    def _touch(self, run_id: str) -> None:
        self._version += 1
        self._changed.pop(run_id, None)  # kept in the order of change
        self._changed[run_id] = self._version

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
                del self._changed[run_id]
