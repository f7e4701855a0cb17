"""``taskbench sweep``: run a sweep file with a progress bar, print the report."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from tqdm import tqdm

from controlcore.errors import TaskbenchError
from controlcore.sweep import (
    METRICS,
    JsonDirectoryStore,
    SweepProgress,
    SweepSpec,
    build_report,
    make_backend,
    render_report,
    run_sweep,
)


def run_sweep_command(args: argparse.Namespace) -> int:
    """Exit status 0 when every cell succeeded, 1 when some failed, 2 for bad input."""
    if args.metric not in METRICS:
        print(f"taskbench: --metric: unknown {args.metric!r}; known: {', '.join(METRICS)}",
              file=sys.stderr)  # fmt: skip
        return 2
    try:
        spec = SweepSpec.from_yaml(Path(args.spec))
        backend = make_backend(args.backend, args.workers, args.address)
    except OSError as exc:
        print(f"taskbench: cannot read {args.spec}: {exc}", file=sys.stderr)
        return 2
    except TaskbenchError as exc:
        print(f"taskbench: {exc}", file=sys.stderr)
        return 2
    bar = tqdm(total=spec.cell_count, unit="cell", file=sys.stderr, desc=spec.name)

    def progress(p: SweepProgress) -> None:
        if p.last is not None:
            k = p.last.key
            bar.set_postfix_str(f"{k.robot} {k.variant} {k.stiffness:g} {p.last.status.value}")
        bar.update(1)

    try:
        result = run_sweep(spec, backend, progress=progress)
    except KeyboardInterrupt:
        print("taskbench: interrupted", file=sys.stderr)
        return 130
    finally:
        bar.close()
        backend.close()
    report = build_report(result, args.metric)
    print(render_report(report))
    cells = result.cells
    simulated = sum(c.sim_time for c in cells)
    print(f"{len(cells)} cells in {result.wall_time:.1f} s wall on {result.workers} "
          f"{result.backend} workers; {simulated:.0f} s simulated, "
          f"{simulated / max(sum(c.wall_time for c in cells), 1e-9):.1f} x real time per "
          f"worker", file=sys.stderr)  # fmt: skip
    if args.store is not None:
        JsonDirectoryStore(args.store).save(result)
    if args.json is not None:
        args.json.write_text(
            json.dumps({"report": report.to_dict(), "result": result.to_dict()}, indent=1)
        )
    return 0 if all(c.ok for c in cells) else 1
