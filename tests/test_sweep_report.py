"""The report's statistics and highlights on a result set made by hand."""

from __future__ import annotations

import json
import statistics

import pytest

from controlcore.errors import UnknownNameError
from controlcore.sweep import (
    CellResult,
    CellStatus,
    ForceSkillResult,
    SweepResult,
    build_report,
    plan_cells,
    render_report,
)
from controlcore.sweep.report import Flag
from tests.sweep_specs import short_press

PLATES = [260.0, 10800.0, 18200.0, 25584.0, 54600.0]
SETTLE: dict[
    str, list[float | None]
] = {  # robot -> settle time per plate [s]; ur5 260 stands out, panda 54600 fails
    "ur5": [9.0, 1.0, 1.1, 0.9, 1.0],
    "panda": [1.5, 1.4, 1.6, 1.5, None],
}


def made_result() -> SweepResult:
    spec = short_press(grid={"robots": list(SETTLE), "stiffness": PLATES})
    cells = []
    for params in plan_cells(spec):
        k = params.key
        settle = SETTLE[k.robot][PLATES.index(k.stiffness)]
        push = ForceSkillResult("program.root.children[2]", 3.0, 10.0, 3.0, settle, 12.0, 0)
        ok = settle is not None
        status, error = (CellStatus.SUCCEEDED, "") if ok else (CellStatus.FAILED, "overload")
        cells.append(CellResult(params.index, k, params.seed, status, error, 5.0, 4, 0, (push,)))
    return SweepResult("hand-made", spec, tuple(cells), False, "local", 1, 1.0)


def test_row_and_column_statistics_are_population_mean_and_std() -> None:
    (table,) = build_report(made_result()).tables
    assert table.robots == ("ur5", "panda") and table.stiffness == tuple(PLATES)
    ur5, panda = table.rows
    values = [v for v in SETTLE["ur5"] if v is not None]
    assert ur5.mean == pytest.approx(statistics.fmean(values))
    assert ur5.std == pytest.approx(statistics.pstdev(values))
    assert (panda.n, panda.mean) == (4, pytest.approx(1.5))  # the failed plate is left out
    first = table.columns[0]
    assert (first.mean, first.std) == (pytest.approx(5.25), pytest.approx(3.75))
    assert (table.columns[4].mean, table.columns[4].n) == (pytest.approx(1.0), 1)


def test_outliers_and_failures_are_flagged_and_nothing_else() -> None:
    (table,) = build_report(made_result()).tables
    flags = [[c.flag for c in row] for row in table.cells]
    assert flags == [
        [Flag.OUTLIER, Flag.NONE, Flag.NONE, Flag.NONE, Flag.NONE],
        [Flag.NONE, Flag.NONE, Flag.NONE, Flag.NONE, Flag.FAILED],
    ]


def test_the_text_table_and_the_json_carry_the_same_numbers() -> None:
    report = build_report(made_result())
    text = render_report(report)
    assert "9.00*" in text and "-!" in text and "1 of 10 cells failed" in text
    assert "overload" in text
    data = json.loads(json.dumps(report.to_dict()))
    assert data["tables"][0]["rows"][1]["mean"] == pytest.approx(1.5)
    assert data["tables"][0]["cells"][0][0]["flag"] == "outlier"


def test_the_success_metric_counts_failures_as_zero() -> None:
    (table,) = build_report(made_result(), "success").tables
    assert [s.mean for s in table.rows] == [pytest.approx(1.0), pytest.approx(0.8)]


def test_an_unknown_metric_lists_the_known_ones() -> None:
    with pytest.raises(UnknownNameError, match="known: settle_time, cycle_time"):
        build_report(made_result(), "speed")
