"""The server's sweep service: start, watch, cancel and read sweeps."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from controlcore.errors import RuntimeStateError, SweepSpecError, UnknownNameError
from controlcore.sweep import JsonDirectoryStore, SweepResult, SweepSpec
from server.routes.problems import field_detail
from server.sweeps import SweepService, SweepState, SweepStatus
from tests.sweep_specs import short_press


def wait_until_ended(service: SweepService, sweep_id: str) -> SweepStatus:
    while not (status := service.progress(sweep_id)).state.final:
        time.sleep(0.05)
    return status


def test_a_sweep_runs_in_the_background_and_its_result_is_stored(tmp_path: Path) -> None:
    store = JsonDirectoryStore(tmp_path)
    service = SweepService(store, workers=1)
    try:
        first = service.start(short_press())
        second = service.start(short_press(name="never runs"))
        service.cancel(second)  # queued behind the first: never started
        status = wait_until_ended(service, first)
        assert (status.state, status.done, status.total) == (SweepState.FINISHED, 1, 1)
        assert "ur5 default 10800 N/m: succeeded" in status.last_cell
        result = service.result(first)
        assert result is not None and result.cells[0].ok
        assert wait_until_ended(service, second).state is SweepState.CANCELLED
        assert store.ids() == sorted([first, second])
        cancelled = service.result(second)
        assert cancelled is not None and cancelled.cancelled
        assert [c.status.value for c in cancelled.cells] == ["cancelled"]
        with pytest.raises(RuntimeStateError, match="already ended"):
            service.cancel(first)
        with pytest.raises(UnknownNameError, match="unknown sweep"):
            service.progress("nope")
    finally:
        service.close()


def test_an_invalid_spec_becomes_the_apis_validation_detail() -> None:
    with pytest.raises(SweepSpecError) as caught:
        short_press(grid={"stiffness": [260.0, 0.0]})
    (detail,) = field_detail(caught.value.field, caught.value.reason)
    assert detail["loc"] == ["body", "grid", "stiffness", 1]
    assert "greater than 0" in str(detail["msg"])


def test_a_stored_sweep_is_known_after_a_restart(tmp_path: Path) -> None:
    store = JsonDirectoryStore(tmp_path)
    service = SweepService(store, workers=1)
    try:
        sweep_id = service.start(short_press())
        wait_until_ended(service, sweep_id)
    finally:
        service.close()
    again = SweepService(store, workers=1)  # a new process: nothing in memory
    try:
        status = again.progress(sweep_id)
        assert (status.state, status.done, status.total) == (SweepState.FINISHED, 1, 1)
        assert [s.id for s in again.sweeps()] == [sweep_id]
        result = again.result(sweep_id)
        assert result is not None and result.cells[0].ok
        with pytest.raises(RuntimeStateError, match="already ended"):
            again.cancel(sweep_id)
    finally:
        again.close()


def test_a_stored_sweep_loads_after_its_program_stopped_planning(tmp_path: Path) -> None:
    """A stored spec is read back as it ran: the library may have changed since."""
    spec = short_press()
    stored = SweepResult("old", spec, (), False, "local", 1, 0.0).to_dict()
    broken = {"name": "press_on_plate", "overrides": {"press_and_hold": {"seconds": -1.0}}}
    with pytest.raises(SweepSpecError, match="below the minimum"):
        SweepSpec.from_dict({**stored["spec"], "program": broken})
    stored["spec"]["program"] = broken
    (tmp_path / "old.json").write_text(json.dumps(stored))
    service = SweepService(JsonDirectoryStore(tmp_path), workers=1)
    try:
        status = service.progress("old")
        assert (status.name, status.state, status.total) == ("short press", SweepState.FINISHED, 0)
        assert [s.id for s in service.sweeps()] == ["old"]
        result = service.result("old")
        assert result is not None and result.spec.program.overrides == broken["overrides"]
    finally:
        service.close()
