"""``synthesize``: from an identified velocity model to a certified, discretized ARF controller.

Steps: integrator augmentation, design scaling, the LMIs, bisection on the decay rate,
reconstruction, acceptance checks, unscaling, prefilter, discretization at the control rate.
When no decay rate is feasible, the problem is re-solved with single constraint families
dropped, and the error names the ones whose removal makes it feasible.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import numpy as np

from controlcore.errors import SynthesisError, SynthesisInfeasibleError, SynthesisInputError
from controlcore.identification.modal import ModalModel
from controlcore.synthesis.acceptance import check_acceptance
from controlcore.synthesis.bisection import DEFAULT_SOLVERS, BisectionStep, bisect_decay, solve_at
from controlcore.synthesis.lmi import FAMILIES, ArfProblem, build_arf_problem
from controlcore.synthesis.plant import PositionPlant, plant_from_modal
from controlcore.synthesis.reconstruction import reconstruct
from controlcore.synthesis.region import PoleRegion
from controlcore.synthesis.result import SolveStats, SynthesisResult
from controlcore.synthesis.scaling import DesignScaling

# families dropped one group at a time when diagnosing, and the inputs that relax them
_RELAX: tuple[tuple[tuple[str, ...], str], ...] = (
    (("f",), "shrink the initial-state box x0_box"),
    (("de",), "raise u_max"),
    (("g", "h"), "widen the pole region (raise rho or theta_max)"),
    (("c",), "shrink x0_box or raise u_max (saturated vertices)"),
)


def diagnose(problem: ArfProblem, delta: float, solvers: Sequence[str]) -> SynthesisInfeasibleError:
    """Which constraint family groups, dropped alone, make the problem feasible at ``delta``."""
    culprits: list[str] = []
    hints: list[str] = []
    for group, hint in _RELAX:
        sub = ArfProblem(problem.plant, problem.region, problem.delta, problem.variables,
                         problem.families, problem.without(set(group)), problem.margin)  # fmt: skip
        if solve_at(sub, delta, solvers)[0]:
            culprits += group
            hints.append(f"{' and '.join(FAMILIES[g] for g in group)}: {hint}")
    hint = "conflicting: " + "; or ".join(hints)
    if not hints:
        hint = "no single constraint family is to blame; relax several inputs at once"
    return SynthesisInfeasibleError(
        f"no decay rate >= {delta:g}/s is feasible", tuple(culprits), hint
    )


def synthesize(
    model: ModalModel | PositionPlant,
    u_max: float,
    x0_box: Sequence[float],
    rho: float,
    theta_max: float,
    control_rate_hz: float,
    *,
    tolerance: float = 0.1,
    solvers: Sequence[str] = DEFAULT_SOLVERS,
    margin: float = 1e-6,
    min_delta: float = 1e-3,
    time_limit: float | None = None,
    progress: Callable[[BisectionStep], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> SynthesisResult:
    """Synthesize the ARF position controller for one axis.

    model: the identified velocity model (commanded -> measured velocity), or the position
    plant already augmented; u_max: the speed bound [m/s]; x0_box: half-widths of the certified
    initial states (position [m], velocity [m/s], acceleration [m/s^2], jerk [m/s^3] ..., one
    per plant state); rho, theta_max: the pole region (see PoleRegion); control_rate_hz: the
    rate of the discrete controller. See ``bisect_decay`` for tolerance, time_limit, progress
    and cancel. Raises SynthesisInputError, SynthesisInfeasibleError (naming the constraint
    families to relax), SynthesisCancelledError, or SynthesisError when the acceptance checks
    fail.
    """
    start = time.perf_counter()
    plant = plant_from_modal(model) if isinstance(model, ModalModel) else model
    if not (math.isfinite(control_rate_hz) and control_rate_hz > 0.0):
        raise SynthesisInputError("control_rate_hz", f"must be positive, got {control_rate_hz}")
    region = PoleRegion(rho, theta_max)
    scaling = DesignScaling.from_box(plant, tuple(float(v) for v in x0_box), u_max)
    design = scaling.scale_plant(plant)
    problem = build_arf_problem(design, region, box=scaling.box, margin=margin)
    outcome = bisect_decay(problem, tolerance=tolerance, solvers=solvers, min_delta=min_delta,
                           time_limit=time_limit, progress=progress, cancel=cancel)  # fmt: skip
    if outcome.delta is None or outcome.values is None or outcome.solver is None:
        raise diagnose(problem, min_delta, solvers)
    rec = reconstruct(design, outcome.values)
    report = check_acceptance(design, rec.controller, rec.P, outcome.delta, region, scaling.box,
                              1.0 / control_rate_hz)  # fmt: skip
    if not report.passed:
        raise SynthesisError(
            f"the controller for delta = {outcome.delta:.4g}/s fails its acceptance checks: "
            + "; ".join(report.failures())
        )
    physical = scaling.unscale_controller(rec.controller).with_prefilter(plant)
    poles = np.linalg.eigvals(physical.closed_loop(plant))
    stats = SolveStats(outcome.steps, outcome.solver, outcome.stop_reason,
                       time.perf_counter() - start)  # fmt: skip
    return SynthesisResult(
        plant=plant, u_max=float(u_max), x0_box=tuple(float(v) for v in x0_box), rho=rho,
        theta_max=theta_max, control_rate_hz=control_rate_hz, delta=outcome.delta,
        continuous=physical, discrete=physical.discretize(1.0 / control_rate_hz),
        closed_loop_poles=tuple(complex(p) for p in sorted(poles, key=lambda p: (p.real, p.imag))),
        acceptance=report, P=rec.P, T=scaling.T, stats=stats,
    )  # fmt: skip
