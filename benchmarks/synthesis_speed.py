"""ARF synthesis: wall time, bisection, and the synthesized controller's step against the bound
and the trapezoidal baseline.

Per case: the median synthesis wall time over ``--runs`` runs (build, bisection, reconstruction,
acceptance checks), the number of bisection steps, the certified decay rate, and a step of
``distance`` simulated at the control rate: the ARF's 2 % settle time and overshoot, the
time-optimal bound (distance / u_max + the velocity model's lag, -G'(0)/G(0)), the command's
total variation over 2 u_max (1 for a single accelerate-brake, more for control oscillation),
and a trapezoid with the same v_max = u_max. The step is simulated twice: on the design model
(PT2 + Pade) and on the PT2 with a true input delay of t_d (whole ticks), the way the robot
behaves; the trapezoid runs on the latter.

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
from scipy import signal

from controlcore.controllers.arf import ArfController
from controlcore.controllers.trapezoid import TrapezoidController
from controlcore.identification.step_fit import StepFit
from controlcore.synthesis import (
    PositionPlant,
    StepResponse,
    SynthesisResult,
    integrate_velocity_model,
    simulate_step,
    synthesize,
)
from controlcore.synthesis.reference import REFERENCE, REFERENCE_BOX, ROBOT, ROBOT_BOX


@dataclass(frozen=True)
class Case:
    name: str
    model: StepFit
    u_max: float  # [m/s]
    box: tuple[float, ...]
    rho: float
    theta_max: float
    rate: float  # [Hz]
    distance: float  # [m]
    a_max: float  # [m/s^2] for the trapezoid


CASES = (
    Case("reference", REFERENCE, 2.0, REFERENCE_BOX, 100.0, 75.0, 125.0, 1.0, 10.0),
    # the dissertation's robot region (rho 150, theta_max 50) is infeasible for this servo: its
    # poles (-30 +- 40j) lie far outside a cone of tan 1/3; theta_max 150 (45 degrees) and 300
    Case("robot", ROBOT, 0.2, ROBOT_BOX, 150.0, 150.0, 125.0, 0.3, 1.2),
    Case("robot-wide", ROBOT, 0.2, ROBOT_BOX, 150.0, 300.0, 125.0, 0.3, 1.2),
)


def lag(model: StepFit) -> float:
    """Mean delay of the velocity model, -G'(0)/G(0) = 2 d T + t_d [s]."""
    return 2.0 * model.damping * model.time_constant + model.delay


def delayed_plant(model: StepFit) -> PositionPlant:
    """The PT2 of ``model`` without its Pade fraction (the delay is simulated in ticks)."""
    t, d = model.time_constant, model.damping
    a, b, c, _ = signal.tf2ss([model.gain], [t * t, 2.0 * d * t, 1.0])
    return integrate_velocity_model(a, b, c)


def variation(step: StepResponse, u_max: float) -> float:
    """Total variation of the command from rest, over 2 u_max."""
    return float(np.sum(np.abs(np.diff(np.concatenate([[0.0], step.command]))))) / (2 * u_max)


def run_case(case: Case, runs: int) -> dict[str, Any]:
    times: list[float] = []
    result: SynthesisResult | None = None
    for _ in range(runs):
        t0 = time.perf_counter()
        result = synthesize(
            case.model.modal(), case.u_max, case.box, case.rho, case.theta_max, case.rate
        )
        times.append(time.perf_counter() - t0)
    assert result is not None
    period = 1.0 / case.rate
    duration = 3.0 * case.distance / case.u_max + 1.0
    arf = simulate_step(result.plant, ArfController(result), case.distance, duration, period)
    real, ticks = delayed_plant(case.model), round(case.model.delay / period)
    arf_real = simulate_step(real, ArfController(result), case.distance, duration, period,
                             input_delay=ticks)  # fmt: skip
    trap = simulate_step(real, TrapezoidController(case.u_max, case.a_max), case.distance,
                         duration, period, input_delay=ticks)  # fmt: skip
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
        "arf_command_variation": variation(arf, case.u_max),
        "delayed_arf_settle_s": arf_real.settle_time(),
        "delayed_arf_overshoot": arf_real.overshoot(),
        "delayed_arf_command_variation": variation(arf_real, case.u_max),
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
              "ARF os %", "u var", "dly ARF s", "dly os %", "dly u var", "trap s",
              "trap os %")  # fmt: skip
    print(" | ".join(f"{h:>9}" for h in header))
    for r in rows:
        cells = (r["case"], f"{r['synth_median_s']:.2f}", r["steps"], r["fallback_steps"],
                 f"{r['delta']:.3g}", f"{r['bound_s']:.3f}", f"{r['arf_settle_s']:.3f}",
                 f"{r['arf_ratio']:.3f}", f"{100 * r['arf_overshoot']:.2f}",
                 f"{r['arf_command_variation']:.2f}", f"{r['delayed_arf_settle_s']:.3f}",
                 f"{100 * r['delayed_arf_overshoot']:.2f}",
                 f"{r['delayed_arf_command_variation']:.2f}",
                 f"{r['trapezoid_settle_s']:.3f}",
                 f"{100 * r['trapezoid_overshoot']:.2f}")  # fmt: skip
        print(" | ".join(f"{c!s:>9}" for c in cells))
    if args.json:
        args.json.write_text(json.dumps({"rows": rows}, indent=1))


if __name__ == "__main__":
    main()
