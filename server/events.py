"""Run events as they happen, each once, published to the hub's ``events`` topic.

The watcher polls the runtime from the stream's producer (never from the control thread): the
active program's monitor events and PPC safeguard activations every poll, the run records'
status transitions every ``scan_period`` and whenever the active run changes, and the loop's
error counter (a failed control tick is a fault).
"""

from __future__ import annotations

import time
from typing import Any

from controlcore.runtime.run import RunRecord, RunStatus
from server.hub import Hub
from server.remote import RemoteRuntime


class EventWatcher:
    """Payloads (``kind`` first): ``status`` {run, status, reason}, ``event`` {run, t, path,
    event}, ``force`` {run, ...the safeguard activation}, ``fault`` {reason, errors}."""

    def __init__(self, runtime: RemoteRuntime, hub: Hub, scan_period: float = 0.25) -> None:
        self.runtime = runtime
        self.hub = hub
        self.scan_period = scan_period
        self._status: dict[str, RunStatus] = {}
        self._primed = False  # the first scan only learns what exists
        self._emitted: dict[str, tuple[int, int]] = {}  # run id -> (events, force events) sent
        self._active: str | None = None
        self._last_scan = -float("inf")
        self._errors = runtime.loop.errors

    def follow(self, runtime: RemoteRuntime) -> None:
        """Watch a new runtime (the cell was rebuilt); runs so far are not news."""
        self.runtime = runtime
        self._errors = runtime.loop.errors
        self.reset()

    def reset(self) -> None:
        """Forget what was seen: the next poll starts afresh (after nobody watched a while)."""
        self._primed = False
        self._status, self._emitted = {}, {}

    def poll(self) -> None:
        active = self.runtime.active_events()
        if not self._primed:  # runs that ended before anyone watched are not news
            self._primed = True
            records = self.runtime.runs()
            self._status = {r.id: r.status for r in records if r.status.final}
            if active is not None:  # nor are the active run's past events
                self._emitted[active[0]] = (len(active[1]), len(active[2]))
        if active is not None:
            run_id = active[0]
            if self._status.get(run_id, RunStatus.QUEUED) is RunStatus.QUEUED:
                if run_id not in self._status:
                    self._transition(run_id, RunStatus.QUEUED, "")
                self._transition(run_id, RunStatus.RUNNING, "")  # before its first events
            self._emit_new(*active)
        active_id = active[0] if active is not None else None
        now = time.monotonic()
        if active_id != self._active or now - self._last_scan >= self.scan_period:
            self._active = active_id
            self._last_scan = now
            self._scan()
        errors = self.runtime.loop.errors
        if errors > self._errors:
            self._errors = errors
            self._publish("fault", reason="a control tick failed (see the server log)",
                          errors=errors)  # fmt: skip

    def _publish(self, kind: str, **fields: Any) -> None:
        self.hub.publish("events", {"kind": kind, **fields})

    def _emit_new(
        self, run_id: str, events: list[dict[str, Any]], force: list[dict[str, Any]]
    ) -> None:
        n_events, n_force = self._emitted.get(run_id, (0, 0))
        for event in events[n_events:]:
            self._publish("event", run=run_id, **event)
        for activation in force[n_force:]:
            self._publish("force", run=run_id, **activation)
        self._emitted[run_id] = (max(n_events, len(events)), max(n_force, len(force)))

    def _transition(self, run_id: str, status: RunStatus, reason: str) -> None:
        self._status[run_id] = status
        self._publish("status", run=run_id, status=status.value, reason=reason)

    def _scan(self) -> None:
        records = self.runtime.runs()
        for record in records:
            self._follow(record)
        alive = {r.id for r in records}
        self._status = {k: v for k, v in self._status.items() if k in alive}
        self._emitted = {k: v for k, v in self._emitted.items() if k in alive}

    def _follow(self, record: RunRecord) -> None:
        seen = self._status.get(record.id)
        if seen is record.status:
            return
        if seen is None:
            self._transition(record.id, RunStatus.QUEUED, "")
        if record.status.final:
            if record.started_at is not None and self._status[record.id] is RunStatus.QUEUED:
                self._transition(record.id, RunStatus.RUNNING, "")
            self._emit_new(record.id, record.events, record.force_events)
            self._transition(record.id, record.status, record.reason)
        elif record.status is not RunStatus.QUEUED:
            self._transition(record.id, record.status, record.reason)
