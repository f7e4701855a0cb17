"""Running sweeps: the same metrics on every backend, failing cells reported, cancellation,
storage."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest
import ray

from controlcore.errors import UnknownNameError
from controlcore.sweep import (
    CellStatus,
    JsonDirectoryStore,
    LocalBackend,
    RayBackend,
    SweepProgress,
    build_report,
    plan_cells,
    render_report,
    run_cell,
    run_sweep,
)
from tests.sweep_specs import short_press


def noisy_grid() -> dict[str, object]:
    """Two plates, a noisy sensor, two seeds: metrics that depend on every input."""
    return {"robots": ["ur5"], "stiffness": [10800.0, 54600.0], "noise_force": [1.0]}


@pytest.fixture(scope="module")
def ray_instance() -> Iterator[None]:
    ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
    yield
    ray.shutdown()


def test_local_pool_and_ray_give_identical_metrics(ray_instance: None) -> None:
    spec = short_press(grid=noisy_grid(), repetitions=2)
    local = run_sweep(spec, workers=2)
    remote = run_sweep(spec, RayBackend())
    assert (local.backend, remote.backend) == ("local", "ray")
    assert all(c.status is CellStatus.SUCCEEDED for c in local.cells)
    assert [c.metrics() for c in local.cells] == [c.metrics() for c in remote.cells]
    first, second = local.cells[0], local.cells[1]  # one plate, repetitions 0 and 1
    assert (first.seed, second.seed) == (0, 1)
    assert first.force_skills[0].peak_force != second.force_skills[0].peak_force  # seeded noise
    assert first.force_skills[0].settle_time is not None


def test_a_failing_cell_is_reported_and_the_others_run() -> None:
    variants = {"gentle": {}, "overload": {"press_and_hold": {"force": 80.0, "seconds": 5.0}}}
    spec = short_press(grid={"robots": ["ur5"], "variants": variants})  # overload: 60 N
    progress: list[SweepProgress] = []
    result = run_sweep(spec, workers=1, progress=progress.append)
    gentle, overload = result.cells
    assert gentle.ok and gentle.status is CellStatus.SUCCEEDED and gentle.cycle_time is not None
    assert not overload.ok and overload.status is CellStatus.FAILED
    assert "overload" in overload.error
    assert [(p.done, p.total) for p in progress] == [(1, 2), (2, 2)]
    report = build_report(result)
    assert report.failed == 1 and "overload" in report.failures[0][1]
    assert "1 of 2 cells failed" in render_report(report)


def test_a_cell_past_its_time_limit_times_out() -> None:
    (params,) = plan_cells(short_press(max_time=0.5))
    result = run_cell(params)
    assert result.status is CellStatus.TIMEOUT and not result.ok
    assert "time limit of 0.5 s" in result.error
    assert result.cycle_time is None and 0.5 <= result.sim_time < 1.0


def test_a_program_the_robot_refuses_is_that_cells_error() -> None:
    (params,) = plan_cells(short_press())
    bad = params.program.model_copy(update={"root": params.program.root.model_copy(
        update={"skill": "no_such_skill"})})  # fmt: skip
    result = run_cell(type(params)(**{**params.__dict__, "program": bad}))
    assert result.status is CellStatus.ERROR and "no_such_skill" in result.error


def test_stop_when_settled_ends_a_cell_once_the_push_holds_its_band() -> None:
    spec = short_press(program={"name": "press_on_plate"}, stop_when_settled=0.2)  # 2 s hold
    (cell,) = run_sweep(spec, workers=1).cells
    assert cell.status is CellStatus.SETTLED and cell.ok and cell.cycle_time is None
    (push,) = cell.force_skills
    assert push.settle_time is not None
    assert cell.sim_time < push.entered_at + push.settle_time + 0.5  # long before the 2 s


def test_cancelling_runs_no_further_cell_and_the_report_says_so() -> None:
    spec = short_press(grid={"robots": ["ur5"], "stiffness": [260.0, 10800.0, 54600.0]})
    done: list[SweepProgress] = []
    result = run_sweep(spec, LocalBackend(1), progress=done.append, should_stop=lambda: bool(done))
    assert result.cancelled
    assert [c.status for c in result.cells] == [
        CellStatus.SUCCEEDED, CellStatus.CANCELLED, CellStatus.CANCELLED
    ]  # fmt: skip
    report = build_report(result)
    assert (report.cancelled, report.failed, report.sweep_cancelled) == (2, 0, True)
    assert "the sweep was cancelled, 2 cells did not run" in render_report(report)


def test_the_store_gives_back_what_it_kept(tmp_path: Path) -> None:
    result = run_sweep(short_press(max_time=0.2), workers=1)
    store = JsonDirectoryStore(tmp_path / "sweeps")
    store.save(result)
    assert store.ids() == [result.id]
    assert store.load(result.id).to_dict() == result.to_dict()
    with pytest.raises(UnknownNameError, match="unknown sweep"):
        store.load("../etc")
