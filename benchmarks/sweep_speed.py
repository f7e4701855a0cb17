"""How fast a sweep runs: wall time per worker count and backend, and where the time goes.

Runs one sweep file with each worker count (and backend) in turn, checks that every run gives
the same metrics, and prints the wall time, the speed-up over the first run, the simulated
seconds per wall second of each robot's cells (inside a worker) and the fixed cost of a sweep
(worker start and the first runtime, from a sweep of cells that stop at once).

    python benchmarks/sweep_speed.py [--spec PATH] [--workers 1 2] [--ray] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import time
from collections import defaultdict
from pathlib import Path
from typing import Any

from controlcore.sweep import SweepResult, SweepSpec, make_backend, run_sweep

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_SPEC = ROOT / "skill_library" / "sweeps" / "push_transfer.yaml"


def measure(spec: SweepSpec, backend: str, workers: int) -> tuple[SweepResult, dict[str, Any]]:
    runner = make_backend(backend, workers)
    try:
        started = time.perf_counter()
        result = run_sweep(spec, runner)
        wall = time.perf_counter() - started
    finally:
        runner.close()
    per_robot: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])
    for c in result.cells:
        per_robot[c.key.robot][0] += c.sim_time
        per_robot[c.key.robot][1] += c.wall_time
    row = {
        "backend": backend,
        "workers": workers,
        "wall_s": wall,
        "simulated_s": sum(c.sim_time for c in result.cells),
        "sim_per_wall": {r: s / w for r, (s, w) in per_robot.items()},
        "failed": sum(not c.ok for c in result.cells),
    }
    return result, row


def fixed_cost(spec: SweepSpec, workers: int) -> float:
    """Wall time of the same grid with cells that end after one tick [s]."""
    quick = spec.model_copy(update={"max_time": 1e-3})
    started = time.perf_counter()
    run_sweep(quick, workers=workers)
    return time.perf_counter() - started


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, default=DEFAULT_SPEC)
    parser.add_argument("--workers", type=int, nargs="+", default=[1, 2])
    parser.add_argument("--ray", action="store_true", help="also on a local Ray instance")
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    spec = SweepSpec.from_yaml(args.spec)
    runs = [("local", w) for w in args.workers] + ([("ray", max(args.workers))] if args.ray else [])
    rows, reference = [], None
    for backend, workers in runs:
        result, row = measure(spec, backend, workers)
        metrics = [c.metrics() for c in result.cells]
        reference = reference or metrics
        row["same_metrics"] = metrics == reference
        rows.append(row)
    overhead = fixed_cost(spec, max(args.workers))
    print(f"{spec.name}: {spec.cell_count} cells, {rows[0]['simulated_s']:.0f} s simulated")
    print(f"{'backend':8s}{'workers':>8s}{'wall [s]':>10s}{'speed-up':>10s}{'same':>6s}  "
          "simulated s per wall s in a worker")  # fmt: skip
    for r in rows:
        rates = ", ".join(f"{k} {v:.1f}" for k, v in sorted(r["sim_per_wall"].items()))
        print(f"{r['backend']:8s}{r['workers']:8d}{r['wall_s']:10.1f}"
              f"{rows[0]['wall_s'] / r['wall_s']:10.2f}{'yes' if r['same_metrics'] else 'NO':>6s}"
              f"  {rates}")  # fmt: skip
    print(f"fixed cost (worker start, first runtime, {spec.cell_count} runtimes): {overhead:.1f} s")
    if args.json:
        args.json.write_text(json.dumps({"runs": rows, "fixed_cost_s": overhead}, indent=2))


if __name__ == "__main__":
    main()
