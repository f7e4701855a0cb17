"""The discrete ARF controller: interface, saturation, offsets, re-discretization, and agreement
with the continuous controller at high rates."""

from __future__ import annotations

import numpy as np
import pytest

from controlcore.controllers.arf import ArfController
from controlcore.synthesis import SynthesisResult, simulate_step, synthesize
from controlcore.synthesis.reference import REFERENCE_BOX, reference_model


@pytest.fixture(scope="module")
def result() -> SynthesisResult:
    return synthesize(reference_model(), 2.0, REFERENCE_BOX, 100.0, 75.0, 125.0, tolerance=0.2)


def continuous_step(
    result: SynthesisResult, target: float, duration: float, h: float
) -> np.ndarray:
    """Position of the continuous loop (plant and controller, real saturation), RK4 step h."""
    plant, k = result.plant, result.continuous
    n = plant.order

    def f(s: np.ndarray) -> np.ndarray:
        x, z = s[:n], s[n:]
        y = plant.C[0] @ x
        u = np.clip(k.C_K[0] @ z + k.D_K[0, 0] * y + k.N_K * target, -result.u_max, result.u_max)
        return np.concatenate(
            [plant.A @ x + plant.B[:, 0] * u, k.A_K @ z + k.B_K[:, 0] * y + k.E_K[:, 0] * u]
        )

    s = np.zeros(2 * n)
    out = []
    for _ in range(round(duration / h)):
        out.append(plant.C[0] @ s[:n])
        k1 = f(s)
        k2 = f(s + h / 2 * k1)
        k3 = f(s + h / 2 * k2)
        k4 = f(s + h * k3)
        s = s + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    return np.array(out)


def test_discrete_agrees_with_continuous_at_10_khz_and_differs_at_25_hz(
    result: SynthesisResult,
) -> None:
    duration = 1.0
    reference = continuous_step(result, 0.5, duration, 1e-4)
    fast = simulate_step(
        result.plant, ArfController(result, control_period=1e-4), 0.5, duration, 1e-4
    )
    assert np.max(np.abs(fast.position - reference)) < 2e-3 * 0.5
    slow = simulate_step(
        result.plant, ArfController(result, control_period=0.04), 0.5, duration, 0.04
    )
    on_slow_grid = reference[::400][: len(slow.position)]
    assert np.max(np.abs(slow.position - on_slow_grid)) > 1e-2 * 0.5


def test_other_rate_rediscretizes_and_dict_input_works(result: SynthesisResult) -> None:
    same = ArfController(result.to_dict())
    assert same.period == pytest.approx(1 / 125)
    assert np.array_equal(same.matrices.Phi, result.discrete.Phi)
    fast = ArfController(result, control_period=1e-3)
    assert fast.period == 1e-3 and not np.allclose(fast.matrices.Phi, result.discrete.Phi)
    with pytest.raises(ValueError, match="control_period"):
        ArfController(result, control_period=0.0)


def test_output_is_saturated_and_points_to_the_target(result: SynthesisResult) -> None:
    c = ArfController(result)
    for target, sign in ((5.0, 1.0), (-5.0, -1.0)):
        c.reset()
        u = c.update(np.array([0.0]), np.array([target]), 1 / 125)
        assert u.shape == (1,) and u[0] == sign * result.u_max


def test_reset_zeroes_the_state_and_start_position_is_the_origin(result: SynthesisResult) -> None:
    c = ArfController(result)
    for _ in range(10):
        c.update(np.array([0.2]), np.array([0.7]), 1 / 125)
    assert np.any(c.z != 0.0)
    c.reset()
    assert np.all(c.z == 0.0)
    # at rest on the target far from zero: nothing to do
    for _ in range(50):
        assert c.update(np.array([3.0]), np.array([3.0]), 1 / 125)[0] == 0.0
    step = simulate_step(result.plant, c, 2.5, 2.0, 1 / 125, start=2.0)
    assert abs(step.position[-1] - 2.5) < 1e-3 and step.overshoot() <= 0.01
