"""The identifying EKF on known linear plants: poles converge, exact propagation is unbiased
where explicit Euler is not, gaps reset the model states, divergence recovers."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.linalg import expm

from controlcore.identification import (
    IdentifyingEKF,
    IEKFSettings,
    ModalModel,
    damping_ratio,
    pair_step,
    real_step,
)

T = 0.001  # [s]
WN, ZETA = 2 * math.pi * 20.0, 0.02  # one 20 Hz mode, 2 % damped
S_TRUE, W_TRUE = -ZETA * WN, WN * math.sqrt(1 - ZETA**2)
B_TRUE = np.array([0.0, (S_TRUE**2 + W_TRUE**2) / W_TRUE])  # unit DC gain
START = ModalModel(((-10.0, 100.0),), (), (0.0, 100.0))


def identify(settings: IEKFSettings, seconds: float = 30.0, noise: float = 0.01,
             gap_at: float | None = None) -> IdentifyingEKF:  # fmt: skip
    """Random velocity steps into the plant, sampled every T; returns the filter."""
    rng = np.random.default_rng(1)
    phi, g, *_ = pair_step(S_TRUE, W_TRUE, B_TRUE, T)
    ekf = IdentifyingEKF(START, T, settings)
    x, u, next_step = np.zeros(2), 0.0, 0.0
    for k in range(int(seconds / T)):
        t = k * T
        if t >= next_step:
            u, next_step = rng.uniform(-1, 1), t + rng.uniform(0.05, 0.3)
        if gap_at is not None and gap_at <= t < gap_at + 0.05:
            x = phi @ x + g @ B_TRUE * u  # samples lost: the plant goes on unseen
            continue
        ekf.update(u, x[0] + noise * rng.standard_normal(), t)
        x = phi @ x + g @ B_TRUE * u
    return ekf


def test_the_exact_block_step_and_its_derivatives() -> None:
    s, w, b = -2.5, 125.0, np.array([0.3, 1.2])
    phi, g, dphi_ds, dphi_dw, dgb_ds, dgb_dw = pair_step(s, w, b, T)
    a = np.array([[s, w], [-w, s]])
    m = expm(np.block([[a, b[:, None]], [np.zeros((1, 3))]]) * T)
    np.testing.assert_allclose(phi, m[:2, :2], atol=1e-12)
    np.testing.assert_allclose(g @ b, m[:2, 2], atol=1e-12)
    h = 1e-6
    for d_phi, d_gb, ds, dw in ((dphi_ds, dgb_ds, h, 0.0), (dphi_dw, dgb_dw, 0.0, h)):
        moved = pair_step(s + ds, w + dw, b, T)
        np.testing.assert_allclose((moved[0] - phi) / h, d_phi, atol=1e-4)
        np.testing.assert_allclose((moved[1] @ b - g @ b) / h, d_gb, atol=1e-6)
    r = -3.0
    p, gamma, _dp, dgamma = real_step(r, T)
    assert p == pytest.approx(math.exp(r * T)) and gamma == pytest.approx((p - 1) / r)
    assert dgamma == pytest.approx((real_step(r + h, T)[1] - gamma) / h, rel=1e-4)


def test_a_20_hz_mode_is_identified_with_exact_propagation() -> None:
    ekf = identify(IEKFSettings(measurement_noise=1e-4))
    s, w = ekf.model().pairs[0]
    assert w == pytest.approx(W_TRUE, rel=0.005)
    assert damping_ratio(s, w) == pytest.approx(ZETA, rel=0.1)
    assert ekf.model().dc_gain() == pytest.approx(1.0, rel=0.02)


def test_explicit_euler_would_quadruple_the_damping() -> None:
    ekf = identify(IEKFSettings(measurement_noise=1e-4, propagation="euler"))
    s, w = ekf.model().pairs[0]
    # the bias of SPEC section 3: s_E ~ s - T w^2 / 2
    assert s == pytest.approx(S_TRUE - T * W_TRUE**2 / 2, rel=0.1)
    assert damping_ratio(s, w) > 3 * ZETA


def test_noise_of_sigma_half_is_tolerated() -> None:
    ekf = identify(IEKFSettings(measurement_noise=0.25), seconds=60.0, noise=0.5)
    s, w = ekf.model().pairs[0]
    assert w == pytest.approx(W_TRUE, rel=0.02)
    assert damping_ratio(s, w) < 3 * ZETA


def test_a_gap_resets_the_model_states_and_identification_goes_on() -> None:
    ekf = identify(IEKFSettings(measurement_noise=1e-4), gap_at=10.0)
    assert ekf.resets == 2  # the start and the gap
    _s, w = ekf.model().pairs[0]
    assert w == pytest.approx(W_TRUE, rel=0.005)


def test_divergence_recovers_to_the_last_good_model() -> None:
    ekf = IdentifyingEKF(START, T)
    ekf.update(0.0, 0.0, 0.0)
    ekf.update(1.0, 0.0, T)
    ekf.remember_good()
    good = ekf.model()
    ekf.update(1.0, float("nan"), 2 * T)
    assert ekf.recoveries == 1
    assert ekf.model() == good


def test_a_pair_and_a_real_pole_are_identified_together() -> None:
    period = 0.004  # 250 Hz
    true = ModalModel(((-3.0, 12.0),), (-20.0,), (0.0, 8.0, 15.0))
    a, b, c = true.matrices()
    m = expm(np.block([[a, b[:, None]], [np.zeros((1, 4))]]) * period)
    ad, bd = m[:3, :3], m[:3, 3]
    rng = np.random.default_rng(2)
    start = ModalModel(((-6.0, 9.0),), (-10.0,), (0.0, 5.0, 5.0))
    ekf = IdentifyingEKF(start, period, IEKFSettings(measurement_noise=1e-4))
    x, u, next_step = np.zeros(3), 0.0, 0.0
    for k in range(int(120 / period)):
        t = k * period
        if t >= next_step:
            u, next_step = rng.uniform(-1, 1), t + rng.uniform(0.2, 1.0)
        ekf.update(u, float(c @ x) + 0.005 * rng.standard_normal(), t)
        x = ad @ x + bd * u
    found = ekf.model()
    (s, w), (r,) = found.pairs[0], found.reals
    assert (s, w, r) == pytest.approx((-3.0, 12.0, -20.0), rel=0.05)
    assert found.dc_gain() == pytest.approx(true.dc_gain(), rel=0.02)


def test_convergence_counts_the_error_only_while_the_data_is_informative() -> None:
    from controlcore.identification import ConvergenceMonitor

    rng = np.random.default_rng(3)
    phi, g, *_ = pair_step(S_TRUE, W_TRUE, B_TRUE, T)
    ekf = IdentifyingEKF(START, T, IEKFSettings(measurement_noise=1e-4))
    monitor = ConvergenceMonitor(ekf, window=500)
    x, u, next_step = np.zeros(2), 0.0, 0.0
    history = []
    for k in range(int(40 / T)):
        t = k * T
        moving = t < 25.0  # then standstill: no excitation, no information
        if moving and t >= next_step:
            u, next_step = rng.uniform(-1, 1), t + rng.uniform(0.05, 0.3)
        if not moving:
            u = 0.0
        error = ekf.update(u, x[0] + 0.01 * rng.standard_normal(), t)
        history.append(monitor.update(error, t))
        x = phi @ x + g @ B_TRUE * u
    first, late, still = history[0], history[24000], history[-1]
    assert late.trace < first.trace / 100  # information gained while moving
    assert still.trace > late.trace  # and lost at standstill (rho lets P grow)
    assert not still.informative
    best = still.best
    assert best is not None and best.pairs[0][1] == pytest.approx(W_TRUE, rel=0.005)
    assert still.best_error <= late.error


def test_a_step_response_fit_recovers_the_pt2_with_delay_and_its_modal_form() -> None:
    from controlcore.identification.step_fit import StepFit, fit_step

    true = StepFit(1.0042, 0.112, 0.3, 0.033, 0.0)
    times = np.arange(0.0, 2.0, 0.004)
    rng = np.random.default_rng(4)
    measured = true.step(times, 0.2) + 0.002 * rng.standard_normal(len(times))
    fit = fit_step(times, measured, 0.2)
    assert (fit.gain, fit.time_constant, fit.damping) == pytest.approx(
        (1.0042, 0.112, 0.3), rel=0.03
    )
    assert fit.delay == pytest.approx(0.033, rel=0.1)
    modal = fit.modal()
    assert list(modal.reals) == sorted(modal.reals)  # each kind sorted by real part
    assert [s for s, _ in modal.pairs] == sorted(s for s, _ in modal.pairs)
    # the modal form has the same step response as the fitted transfer function
    a, b, c = modal.matrices()
    period = times[1] - times[0]
    m = expm(np.block([[a, b[:, None]], [np.zeros((1, len(b) + 1))]]) * period)
    x, response = np.zeros(len(b)), []
    for _ in times:
        response.append(float(c @ x))
        x = m[:-1, :-1] @ x + m[:-1, -1]
    np.testing.assert_allclose(response, fit.step(times), atol=1e-6)


def test_the_model_follows_when_the_plant_gain_drops_to_half() -> None:
    rng = np.random.default_rng(5)
    phi, g, *_ = pair_step(S_TRUE, W_TRUE, B_TRUE, T)
    ekf = IdentifyingEKF(START, T, IEKFSettings(measurement_noise=1e-4))
    x, u, next_step, gain, steps_after = np.zeros(2), 0.0, 0.0, 1.0, 0
    for k in range(int(40 / T)):
        t = k * T
        if t >= next_step:
            u, next_step = rng.uniform(-1, 1), t + rng.uniform(0.05, 0.3)
            steps_after += t >= 20.0
        if t >= 20.0:
            gain = 0.5  # e.g. the robot's speed scaling was halved
        ekf.update(u, x[0] + 0.01 * rng.standard_normal(), t)
        x = phi @ x + g @ B_TRUE * gain * u
        if t >= 20.0 and abs(ekf.model().dc_gain() - 0.5) < 0.05:
            break
    assert abs(ekf.model().dc_gain() - 0.5) < 0.05
    assert steps_after <= 5  # adapted within a few velocity steps (SPEC: 2-3 on real robots)
