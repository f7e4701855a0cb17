"""Transferability sweeps: one program over a grid of robots, plates, latencies, noise levels
and program variants, run headless in parallel (local processes or Ray), with a report.

    spec = SweepSpec.from_yaml(Path("skill_library/sweeps/push_transfer.yaml"))
    result = run_sweep(spec, workers=2)
    print(render_report(build_report(result, "settle_time")))
"""

from controlcore.sweep.backends import Backend, LocalBackend, RayBackend, make_backend
from controlcore.sweep.cell import (
    CellKey,
    CellParams,
    CellResult,
    CellStatus,
    ForceSkillResult,
    run_cell,
)
from controlcore.sweep.metrics import BandMetrics, BandTracker
from controlcore.sweep.render import render_report
from controlcore.sweep.report import METRICS, SweepReport, build_report
from controlcore.sweep.runner import SweepProgress, SweepResult, plan_cells, run_sweep
from controlcore.sweep.spec import SweepSpec
from controlcore.sweep.store import JsonDirectoryStore, SweepStore

__all__ = [
    "METRICS",
    "Backend",
    "BandMetrics",
    "BandTracker",
    "CellKey",
    "CellParams",
    "CellResult",
    "CellStatus",
    "ForceSkillResult",
    "JsonDirectoryStore",
    "LocalBackend",
    "RayBackend",
    "SweepProgress",
    "SweepReport",
    "SweepResult",
    "SweepSpec",
    "SweepStore",
    "build_report",
    "make_backend",
    "plan_cells",
    "render_report",
    "run_cell",
    "run_sweep",
]
