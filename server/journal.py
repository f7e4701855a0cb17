"""The run journal: every run of the cell in the database, from submission to its end.

A run's record is inserted (and committed) before the API acknowledges it; its status changes
are read from the runtime on the records thread a few tens of milliseconds after they happen
and written at once. Runs the runtime has not finished stay *open* here until their final
state is written.
"""

from __future__ import annotations

import threading
from dataclasses import dataclass, replace

from controlcore.errors import UnknownNameError
from controlcore.runtime.run import RunRecord, RunStatus
from server.cell_process import ControlProcessError
from server.remote import RemoteRuntime
from server.store.runs import RunStore, StoredRun


@dataclass(frozen=True)
class Transitions:
    finished: list[StoredRun]  # ended since the last poll, in submission order
    started: list[RunRecord]  # running now, first seen running at this poll


class RunJournal:
    def __init__(self, runs: RunStore) -> None:
        self.runs = runs
        self._lock = threading.Lock()
        self._open: dict[str, tuple[RunStatus, str | None]] = {}  # last written, program name

    def track(self, record: RunRecord, program_name: str | None) -> None:
        """Persist a just-submitted run (committed when this returns)."""
        with self._lock:
            self.runs.insert(record, program_name)
            self._open[record.id] = (record.status, program_name)

    def open_runs(self) -> list[str]:
        with self._lock:
            return list(self._open)

    def interrupt_open(self, reason: str) -> list[StoredRun]:
        """End every open run as interrupted with ``reason`` (its runtime is gone)."""
        ended: list[StoredRun] = []
        with self._lock:
            for run_id, (_, name) in list(self._open.items()):
                stored = self.runs.get(run_id)
                del self._open[run_id]
                if stored is None:
                    continue
                record = replace(stored.record, status=RunStatus.INTERRUPTED, reason=reason)
                self.runs.update(record)
                ended.append(StoredRun(record, name))
        return ended

    def poll(self, runtime: RemoteRuntime) -> Transitions:
        """Write the status changes of the open runs (records thread)."""
        finished: list[StoredRun] = []
        started: list[RunRecord] = []
        with self._lock:
            for run_id, (last, name) in list(self._open.items()):
                try:
                    record = runtime.run(run_id)
                except UnknownNameError:  # not this runtime's (cannot happen while open)
                    continue
                if record.status is last:
                    continue
                self.runs.update(record)
                if record.status.final:
                    del self._open[run_id]
                    finished.append(StoredRun(record, name))
                else:
                    self._open[run_id] = (record.status, name)
                    started.append(record)
        return Transitions(finished, started)

    def get(self, runtime: RemoteRuntime, run_id: str) -> StoredRun | None:
        """The run's current state: live from the runtime while it knows it, else stored."""
        stored = self.runs.get(run_id)
        if stored is None:
            return None
        try:
            return StoredRun(runtime.run(run_id), stored.program_name)
        except (UnknownNameError, ControlProcessError):  # not in this runtime (any more)
            return stored
