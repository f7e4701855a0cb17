"""ARF synthesis: wall time, bisection, and the synthesized controller's step against the bound
and the trapezoidal baseline.

Per case: the median synthesis wall time over ``--runs`` runs (build, bisection, reconstruction,
acceptance checks), the number of bisection steps, the certified decay rate, and a step of
``distance`` simulated at the control rate: the ARF's 2 % settle time and overshoot, the
time-optimal bound (distance / u_max + the velocity model's lag, -G'(0)/G(0)), and a trapezoid
with the same v_max = u_max.

    python benchmarks/synthesis_speed.py [--runs 3] [--json PATH]
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from controlcore.controllers.arf import ArfController
from controlcore.controllers.trapezoid import TrapezoidController
from controlcore.identification.modal import ModalModel
from controlcore.synthesis import SynthesisResult, simulate_step, synthesize
from controlcore.synthesis.reference import (
    REFERENCE_BOX,
    ROBOT_BOX,
    reference_model,
    robot_model,
)


@dataclass(frozen=True)
class Case:
    name: str
    model: ModalModel
    u_max: float  # [m/s]
    box: tuple[float, ...]
    rho: float
    theta_max: float
    rate: float  # [Hz]
    distance: float  # [m]
    a_max: float  # [m/s^2] for the trapezoid


CASES = (
    Case("reference", reference_model(), 2.0, REFERENCE_BOX, 100.0, 75.0, 125.0, 1.0, 10.0),
    Case("robot", robot_model(), 0.2, ROBOT_BOX, 150.0, 150.0, 125.0, 0.3, 1.2),
)


def lag(model: ModalModel) -> float:
    """Mean delay of the velocity model, -G'(0)/G(0) [s]."""
    a, b, c = model.matrices()
    a_inv_b = np.linalg.solve(a, b)
    return float(-(c @ np.linalg.solve(a, a_inv_b)) / (c @ a_inv_b))


def run_case(case: Case, runs: int) -> dict[str, Any]:
    times: list[float] = []
    result: SynthesisResult | None = None
    for _ in range(runs):
        t0 = time.perf_counter()
        result = synthesize(case.model, case.u_max, case.box, case.rho, case.theta_max, case.rate)
        times.append(time.perf_counter() - t0)
    assert result is not None
    period = 1.0 / case.rate
    duration = 3.0 * case.distance / case.u_max + 1.0
    arf = simulate_step(result.plant, ArfController(result), case.distance, duration, period)
    trap = simulate_step(result.plant, TrapezoidController(case.u_max, case.a_max),
                         case.distance, duration, period)  # fmt: skip
    bound = case.distance / case.u_max + lag(case.model)
    solve = [s.solve_time for s in result.stats.steps]
    return {
        "case": case.name,
        "synth_median_s": statistics.median(times),
        "steps": len(result.stats.steps),
        "solve_median_s": statistics.median(solve),
        "fallback_steps": sum(s.solver != "CLARABEL" for s in result.stats.steps),
        "delta": result.delta,
        "bound_s": bound,
        "arf_settle_s": arf.settle_time(),
        "arf_ratio": arf.settle_time() / bound,
        "arf_overshoot": arf.overshoot(),
        "trapezoid_settle_s": trap.settle_time(),
        "trapezoid_overshoot": trap.overshoot(),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--cases", nargs="*", default=[c.name for c in CASES])
    parser.add_argument("--json", type=Path)
    args = parser.parse_args()
    rows = [run_case(c, args.runs) for c in CASES if c.name in args.cases]
    header = ("case", "synth s", "steps", "fallback", "delta", "bound s", "ARF s", "ratio",
              "ARF os %", "trap s", "trap os %")  # fmt: skip
    print(" | ".join(f"{h:>9}" for h in header))
    for r in rows:
        cells = (r["case"], f"{r['synth_median_s']:.2f}", r["steps"], r["fallback_steps"],
                 f"{r['delta']:.3g}", f"{r['bound_s']:.3f}", f"{r['arf_settle_s']:.3f}",
                 f"{r['arf_ratio']:.3f}", f"{100 * r['arf_overshoot']:.2f}",
                 f"{r['trapezoid_settle_s']:.3f}",
                 f"{100 * r['trapezoid_overshoot']:.2f}")  # fmt: skip
        print(" | ".join(f"{c!s:>9}" for c in cells))
    if args.json:
        args.json.write_text(json.dumps({"rows": rows}, indent=1))


if __name__ == "__main__":
    main()
