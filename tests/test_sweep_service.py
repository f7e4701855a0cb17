"""The server's sweep service: start, watch, cancel and read sweeps."""

from __future__ import annotations

import time
from pathlib import Path

import pytest

from controlcore.errors import RuntimeStateError, SweepSpecError, UnknownNameError
from controlcore.sweep import JsonDirectoryStore
from server.sweeps import SweepService, SweepState, SweepStatus, spec_error_detail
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
    (detail,) = spec_error_detail(caught.value)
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
