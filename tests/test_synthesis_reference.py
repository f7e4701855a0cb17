"""The synthesized controller for the SPEC 4 reference plant passes its certificate checks."""

from __future__ import annotations

import json

import numpy as np
import pytest

from controlcore.controllers.arf import ArfController
from controlcore.errors import SynthesisCancelledError
from controlcore.synthesis import (
    BisectionStep,
    SynthesisResult,
    plant_from_modal,
    simulate_step,
    synthesize,
)
from controlcore.synthesis.reference import REFERENCE_BOX, reference_model

RHO, THETA_MAX = 100.0, 75.0


@pytest.fixture(scope="module")
def steps_and_result() -> tuple[list[BisectionStep], SynthesisResult]:
    steps: list[BisectionStep] = []
    result = synthesize(reference_model(), 2.0, REFERENCE_BOX, RHO, THETA_MAX, 125.0,
                        progress=steps.append)  # fmt: skip
    return steps, result


@pytest.fixture(scope="module")
def result(steps_and_result: tuple[list[BisectionStep], SynthesisResult]) -> SynthesisResult:
    return steps_and_result[1]


def test_every_acceptance_check_passes(result: SynthesisResult) -> None:
    assert result.acceptance.passed, result.acceptance.failures()
    assert result.delta > 1.0


def test_poles_lie_in_the_region_and_decay_at_least_delta(result: SynthesisResult) -> None:
    poles = np.array(result.closed_loop_poles)
    assert np.all(poles.real <= -result.delta * (1 - 1e-6))
    assert np.all(poles.real >= -RHO / 2 * (1 + 1e-6))
    assert np.all(np.abs(poles.imag) <= THETA_MAX / RHO * np.abs(poles.real) * (1 + 1e-6))


def test_lyapunov_certificate_holds_in_physical_coordinates(result: SynthesisResult) -> None:
    plant, k = result.plant, result.continuous
    n = plant.order
    s = np.block([[result.T, np.zeros((n, n))], [np.zeros((n, n)), np.eye(n)]])
    p = s.T @ result.P @ s  # xi_design = S xi_physical
    for delta in (np.eye(1), np.zeros((1, 1))):
        a = k.closed_loop(plant, delta)
        assert np.max(np.linalg.eigvalsh(p @ a + a.T @ p)) < 0.0
    obs = plant.observability()
    for corner in np.array(np.meshgrid(*[(-1.0, 1.0)] * n)).reshape(n, -1).T:
        x0 = np.linalg.solve(obs, corner * np.array(REFERENCE_BOX))
        xi0 = np.concatenate([x0, np.zeros(n)])
        assert xi0 @ p @ xi0 <= 1.0 + 1e-6
    # |u_H| <= u_max on the ellipsoid
    h = np.hstack([k.D_H @ plant.C, k.C_H])
    assert np.sqrt((h @ np.linalg.solve(p, h.T))[0, 0]) <= result.u_max * (1 + 1e-6)


def test_step_of_one_metre_settles_without_overshoot(result: SynthesisResult) -> None:
    step = simulate_step(result.plant, ArfController(result), 1.0, 3.0, 1.0 / 125.0)
    assert step.settle_time() < 1.0  # the dissertation reports ~0.8 s
    assert step.overshoot() <= 0.01
    assert np.max(np.abs(step.command)) <= 2.0
    assert abs(step.position[-1] - 1.0) < 1e-3


def test_progress_reports_every_bisection_step(
    steps_and_result: tuple[list[BisectionStep], SynthesisResult],
) -> None:
    steps, result = steps_and_result
    assert steps == list(result.stats.steps)
    assert [s.step for s in steps] == list(range(1, len(steps) + 1))
    feasible = [s.delta for s in steps if s.feasible]
    assert max(feasible) == result.delta
    assert all(s.delta > result.delta for s in steps if not s.feasible)
    assert result.stats.solver == "CLARABEL" and result.stats.wall_time > 0.0


def test_result_survives_a_json_round_trip(result: SynthesisResult) -> None:
    again = SynthesisResult.from_dict(json.loads(json.dumps(result.to_dict())))
    assert again.to_dict() == result.to_dict()
    assert np.array_equal(again.discrete.Phi, result.discrete.Phi)


def test_cancel_stops_before_the_first_solve() -> None:
    with pytest.raises(SynthesisCancelledError):
        synthesize(reference_model(), 2.0, REFERENCE_BOX, RHO, THETA_MAX, 125.0,
                   cancel=lambda: True)  # fmt: skip


def test_time_limit_returns_the_best_certified_controller_so_far() -> None:
    result = synthesize(plant_from_modal(reference_model()), 2.0, REFERENCE_BOX, RHO, THETA_MAX,
                        125.0, time_limit=0.0)  # fmt: skip
    assert result.stats.stop_reason == "time limit"
    assert len(result.stats.steps) == 1 and result.delta == 1.0
    assert result.acceptance.passed
