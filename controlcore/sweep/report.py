"""The transferability report: one metric as tables of robot (rows) by plate stiffness
(columns), one table per variant, latency and noise, with mean and standard deviation per row
(how the program transfers across plates) and per column (across robots).

A table cell is the mean over its repetitions that succeeded. It is highlighted when a
repetition failed or was cancelled, when it has no value (a push that did not settle) or when
it is an outlier: more than ``outlier_std`` standard deviations from the median of its row,
the deviation estimated robustly (1.4826 times the median absolute deviation) so that one bad
plate among five cannot hide itself by inflating the spread (with the plain mean and standard
deviation of five values no value can lie more than 2 deviations out); differences under
``OUTLIER_FLOOR`` of the median never count. The mean and std columns and rows are of the
population (ddof 0).
"""

from __future__ import annotations

import dataclasses
import enum
import statistics
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

from controlcore.errors import UnknownNameError
from controlcore.sweep.cell import CellResult, CellStatus
from controlcore.sweep.runner import SweepResult

OUTLIER_FLOOR = 0.05  # relative to the row median
MAD_TO_STD = 1.4826  # standard deviation of a normal distribution per median absolute deviation


@dataclass(frozen=True)
class Metric:
    unit: str
    decimals: int
    value: Callable[[CellResult], float | None]
    counts_failures: bool = False  # a failed repetition is a value (0), not a gap


METRICS: dict[str, Metric] = {
    "settle_time": Metric("s", 2, lambda c: c.settle_time),
    "cycle_time": Metric("s", 2, lambda c: c.cycle_time),
    "peak_force": Metric("N", 1, lambda c: c.peak_force),
    "band_violations": Metric("", 1, lambda c: float(c.band_violations)),
    "events": Metric("", 1, lambda c: float(c.events)),
    "success": Metric("", 2, lambda c: 1.0 if c.ok else 0.0, counts_failures=True),
}


class Flag(enum.StrEnum):
    NONE = ""
    OUTLIER = "outlier"
    NO_VALUE = "no value"  # e.g. not settled
    FAILED = "failed"
    CANCELLED = "cancelled"


MARKS = {Flag.NONE: " ", Flag.OUTLIER: "*", Flag.NO_VALUE: "-", Flag.FAILED: "!",
         Flag.CANCELLED: "c"}  # fmt: skip


@dataclass(frozen=True)
class Stats:
    mean: float | None
    std: float | None
    n: int

    @staticmethod
    def of(values: Sequence[float | None]) -> Stats:
        ok = [v for v in values if v is not None]
        if not ok:
            return Stats(None, None, 0)
        return Stats(statistics.fmean(ok), statistics.pstdev(ok), len(ok))


@dataclass(frozen=True)
class ReportCell:
    value: float | None  # mean over the repetitions with a value
    spread: Stats  # over the repetitions
    failed: int  # repetitions that did not succeed (cancelled ones not counted)
    cancelled: int
    flag: Flag


@dataclass(frozen=True)
class ReportTable:
    variant: str
    latency_cycles: int
    noise_force: float | None
    robots: tuple[str, ...]  # rows
    stiffness: tuple[float, ...]  # columns [N/m]
    cells: tuple[tuple[ReportCell, ...], ...]  # [row][column]
    rows: tuple[Stats, ...]  # per robot, across the plates
    columns: tuple[Stats, ...]  # per plate, across the robots


@dataclass(frozen=True)
class SweepReport:
    sweep_id: str
    name: str
    metric: str
    unit: str
    decimals: int
    total: int
    failed: int
    cancelled: int
    sweep_cancelled: bool
    tables: tuple[ReportTable, ...]
    failures: tuple[tuple[str, str], ...]  # (cell, reason) of every failed cell

    def to_dict(self) -> dict[str, Any]:
        return dataclasses.asdict(self)


def build_report(
    result: SweepResult, metric: str = "settle_time", outlier_std: float = 2.0
) -> SweepReport:
    if metric not in METRICS:
        raise UnknownNameError("report metric", metric, list(METRICS))
    m = METRICS[metric]
    g = result.spec.grid
    by: dict[tuple[str, str, float, int, float | None], list[CellResult]] = {}
    for c in result.cells:
        k = c.key
        by.setdefault((k.variant, k.robot, k.stiffness, k.latency_cycles, k.noise_force),
                      []).append(c)  # fmt: skip
    tables = []
    for variant in g.variants:
        for latency in g.latency_cycles:
            for noise in g.noise_force:
                grid = [
                    [_cell(by[(variant, r, k, latency, noise)], m) for k in g.stiffness]
                    for r in g.robots
                ]
                grid = [_mark_outliers(row, outlier_std) for row in grid]
                columns = [[row[j].value for row in grid] for j in range(len(g.stiffness))]
                tables.append(ReportTable(
                    variant, latency, noise, tuple(g.robots), tuple(g.stiffness),
                    tuple(tuple(row) for row in grid),
                    tuple(Stats.of([c.value for c in row]) for row in grid),
                    tuple(Stats.of(column) for column in columns),
                ))  # fmt: skip
    failed = [c for c in result.cells if not c.ok and c.status is not CellStatus.CANCELLED]
    return SweepReport(
        sweep_id=result.id,
        name=result.spec.name,
        metric=metric,
        unit=m.unit,
        decimals=m.decimals,
        total=len(result.cells),
        failed=len(failed),
        cancelled=sum(c.status is CellStatus.CANCELLED for c in result.cells),
        sweep_cancelled=result.cancelled,
        tables=tuple(tables),
        failures=tuple((_describe(c), f"{c.status.value}: {c.error}") for c in failed),
    )


def _cell(reps: list[CellResult], m: Metric) -> ReportCell:
    cancelled = sum(c.status is CellStatus.CANCELLED for c in reps)
    failed = sum(not c.ok for c in reps) - cancelled
    counted = [c for c in reps if c.status is not CellStatus.CANCELLED]
    values = [m.value(c) for c in counted if c.ok or m.counts_failures]
    spread = Stats.of(values)
    if cancelled:
        flag = Flag.CANCELLED
    elif failed and not m.counts_failures:
        flag = Flag.FAILED
    elif spread.mean is None:
        flag = Flag.NO_VALUE
    else:
        flag = Flag.NONE
    return ReportCell(spread.mean, spread, failed, cancelled, flag)


def _mark_outliers(row: list[ReportCell], k: float) -> list[ReportCell]:
    values = [c.value for c in row if c.value is not None]
    if len(values) < 3:
        return row
    median = statistics.median(values)
    sigma = MAD_TO_STD * statistics.median([abs(v - median) for v in values])
    limit = max(k * sigma, OUTLIER_FLOOR * abs(median))
    return [
        dataclasses.replace(c, flag=Flag.OUTLIER)
        if c.flag is Flag.NONE and c.value is not None and abs(c.value - median) > limit
        else c
        for c in row
    ]


def _describe(c: CellResult) -> str:
    k = c.key
    noise = "" if k.noise_force is None else f", noise {k.noise_force:g} N"
    return (
        f"#{c.index} {k.robot} {k.variant} {k.stiffness:g} N/m, latency +{k.latency_cycles}"
        f"{noise}, repetition {k.repetition}"
    )
