"""Bisection on the decay rate delta: the largest delta for which the LMIs are feasible.

The upper bound is found by doubling from 1 (never beyond rho / 2, where the region ends), then
the interval is halved until its width is below ``tolerance`` times its lower end. Every
feasibility problem goes to the solvers in order (Clarabel first, SCS as fallback); a solver
that fails or reports reduced accuracy hands over to the next one, and when all fail the step
counts as infeasible. A clear ``infeasible`` answer is final. A reduced-accuracy answer whose
point satisfies every constraint when checked (eigenvalues of each LMI, margins included)
counts as feasible: near the largest delta that saves the fallback's much longer solve.
"""

from __future__ import annotations

import time
import warnings
from collections.abc import Callable, Sequence
from dataclasses import dataclass

import cvxpy as cp
import numpy as np
from numpy.typing import NDArray

from controlcore.errors import SynthesisCancelledError
from controlcore.synthesis.lmi import ArfProblem

Matrix = NDArray[np.float64]

DEFAULT_SOLVERS = ("CLARABEL", "SCS")
# per-solver options: SCS is bounded so that a fallback cannot dominate the synthesis time
SOLVER_OPTIONS: dict[str, dict[str, float]] = {"SCS": {"max_iters": 1000, "time_limit_secs": 0.25}}


@dataclass(frozen=True)
class BisectionStep:
    step: int  # 1-based
    delta: float  # [1/s]
    feasible: bool
    solve_time: float  # [s] wall time of this step, every solver tried included
    solver: str | None  # the solver that decided, None when all failed
    status: str  # the deciding solver's status, or the last failure


@dataclass(frozen=True)
class BisectionOutcome:
    delta: float | None  # the largest feasible decay rate found [1/s], None: none feasible
    values: dict[str, Matrix] | None  # the LMI variables at that delta
    solver: str | None  # the solver of that solution
    steps: tuple[BisectionStep, ...]
    stop_reason: str  # "converged", "region bound", "time limit", "no feasible delta"


def satisfied(problem: cp.Problem, tol: float = 1e-7) -> bool:
    """Every constraint of the solved ``problem`` holds at its point to ``tol`` (relative to
    the largest entry; a tenth of the default strictness margin, so strict LMIs stay strict)."""
    for con in problem.constraints:
        value = con.args[0].value if isinstance(con, cp.constraints.PSD) else None
        if value is not None:
            sym = (value + value.T) / 2.0
            scale = max(1.0, float(np.max(np.abs(sym))))
            if float(np.min(np.linalg.eigvalsh(sym))) < -tol * scale:
                return False
        elif con.violation() is None or float(np.max(con.violation())) > tol:
            return False
    return True


def solve_at(
    problem: ArfProblem, delta: float, solvers: Sequence[str]
) -> tuple[bool, str | None, str]:
    """Solve the feasibility problem at ``delta``: (feasible, deciding solver, status)."""
    problem.delta.value = delta
    status = "not solved"
    for name in solvers:
        prob = problem.for_solver(name)
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # reduced accuracy is handled by status below
                prob.solve(solver=name, **SOLVER_OPTIONS.get(name, {}))
        except cp.SolverError as exc:
            status = f"{name} failed: {exc}"
            continue
        status = str(prob.status)
        if status == cp.OPTIMAL:
            return True, name, status
        if status == cp.INFEASIBLE:
            return False, name, status
        if status == cp.OPTIMAL_INACCURATE and satisfied(prob, 0.1 * problem.margin):
            return True, name, f"{status} (verified)"
    return False, None, status


def bisect_decay(
    problem: ArfProblem,
    *,
    tolerance: float = 0.1,
    solvers: Sequence[str] = DEFAULT_SOLVERS,
    min_delta: float = 1e-3,
    time_limit: float | None = None,
    progress: Callable[[BisectionStep], None] | None = None,
    cancel: Callable[[], bool] | None = None,
) -> BisectionOutcome:
    """Find the largest feasible decay rate. ``tolerance``: relative width of the final
    interval; ``min_delta`` [1/s]: below it the problem counts as infeasible; ``time_limit``
    [s]: stop with the best delta so far (raises SynthesisCancelledError if there is none yet);
    ``progress`` is called after every step; ``cancel()`` returning True stops with
    SynthesisCancelledError before the next step."""
    start = time.perf_counter()
    cap = problem.region.rho / 2.0
    steps: list[BisectionStep] = []
    best: tuple[float, dict[str, Matrix], str] | None = None

    def run(delta: float) -> bool:
        nonlocal best
        if cancel is not None and cancel():
            raise SynthesisCancelledError("synthesis cancelled")
        t0 = time.perf_counter()
        feasible, solver, status = solve_at(problem, delta, solvers)
        if feasible and solver is not None:
            best = (delta, problem.variables.values(), solver)
        step = BisectionStep(len(steps) + 1, delta, feasible, time.perf_counter() - t0, solver,
                             status)  # fmt: skip
        steps.append(step)
        if progress is not None:
            progress(step)
        return feasible

    def out_of_time() -> bool:
        return time_limit is not None and time.perf_counter() - start > time_limit

    def outcome(reason: str) -> BisectionOutcome:
        if best is None:
            if reason == "time limit":
                raise SynthesisCancelledError(
                    f"time limit of {time_limit} s reached before any feasible decay rate"
                )
            return BisectionOutcome(None, None, None, tuple(steps), "no feasible delta")
        return BisectionOutcome(best[0], best[1], best[2], tuple(steps), reason)

    lo, hi = 0.0, min(1.0, cap)
    if run(hi):  # double until infeasible or at the region's bound
        while True:
            lo, hi = hi, min(2.0 * hi, cap)
            if lo >= cap:
                return outcome("region bound")
            if out_of_time():
                return outcome("time limit")
            if not run(hi):
                break
    else:  # halve down to the first feasible delta
        while True:
            lo = hi / 2.0
            if lo < min_delta:
                return outcome("no feasible delta")
            if out_of_time():
                return outcome("time limit")
            if run(lo):
                break
            hi = lo
    while hi - lo > tolerance * lo:
        if out_of_time():
            return outcome("time limit")
        mid = 0.5 * (lo + hi)
        if run(mid):
            lo = mid
        else:
            hi = mid
    return outcome("converged")
