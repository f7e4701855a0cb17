"""The report as text: one table per variant, latency and noise, marks for highlighted cells."""

from __future__ import annotations

from controlcore.sweep.report import MARKS, Flag, ReportTable, Stats, SweepReport

WIDTH = 10  # characters per column


def render_report(report: SweepReport) -> str:
    unit = f" [{report.unit}]" if report.unit else ""
    lines = [f"{report.name}: {report.metric}{unit}, {report.total} cells"]
    for table in report.tables:
        lines += ["", *_table(table, report.decimals)]
    legend = ", ".join(f"{MARKS[f]} {f.value}" for f in Flag if f is not Flag.NONE)
    lines += ["", f"marks: {legend}"]
    summary = f"{report.failed} of {report.total} cells failed"
    if report.sweep_cancelled:
        summary += f"; the sweep was cancelled, {report.cancelled} cells did not run"
    lines.append(summary)
    lines += [f"  {cell}: {reason}" for cell, reason in report.failures]
    return "\n".join(lines)


def _table(t: ReportTable, decimals: int) -> list[str]:
    noise = "profile noise" if t.noise_force is None else f"noise {t.noise_force:g} N"
    title = f"{t.variant} (latency +{t.latency_cycles} cycles, {noise})"
    header = f"{'robot':10s}" + "".join(f"{k:>{WIDTH}g}" for k in t.stiffness)
    lines = [title, header + f"{'mean':>{WIDTH}s}{'std':>{WIDTH}s}"]
    for robot, cells, stats in zip(t.robots, t.cells, t.rows, strict=True):
        text = "".join(_number(c.value, decimals, MARKS[c.flag]) for c in cells)
        lines.append(f"{robot:10s}{text}{_stats(stats, decimals)}")
    lines.append(f"{'mean':10s}" + "".join(_number(s.mean, decimals) for s in t.columns))
    lines.append(f"{'std':10s}" + "".join(_number(s.std, decimals) for s in t.columns))
    return lines


def _number(value: float | None, decimals: int, mark: str = " ") -> str:
    text = "-" if value is None else f"{value:.{decimals}f}"
    return f"{text:>{WIDTH - 1}s}{mark}"


def _stats(s: Stats, decimals: int) -> str:
    return _number(s.mean, decimals) + _number(s.std, decimals)
