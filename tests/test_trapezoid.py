"""The trapezoidal baseline reaches its target within v_max and a_max."""

from __future__ import annotations

import numpy as np
import pytest

from controlcore.controllers.trapezoid import TrapezoidController, TrapezoidProfile
from controlcore.synthesis import plant_from_modal, simulate_step
from controlcore.synthesis.reference import robot_model


def test_profile_respects_limits_and_ends_on_the_distance() -> None:
    prof = TrapezoidProfile(0.3, v_max=0.2, a_max=1.0)
    assert not prof.triangular
    t = np.arange(0.0, prof.duration + 0.1, 1e-3)
    p, v = np.array([prof.sample(x) for x in t]).T
    assert np.max(np.abs(v)) <= 0.2 + 1e-12
    assert np.max(np.abs(np.diff(v))) <= 1.0 * 1e-3 + 1e-12
    assert p[-1] == pytest.approx(0.3) and v[-1] == 0.0
    assert prof.duration == pytest.approx(0.3 / 0.2 + 0.2 / 1.0)  # distance/v_max + v_max/a_max


def test_short_move_is_triangular_and_negative_moves_mirror() -> None:
    prof = TrapezoidProfile(-0.01, v_max=0.2, a_max=1.0)
    assert prof.triangular
    assert prof.v_peak == pytest.approx(np.sqrt(0.01 * 1.0)) and prof.v_peak < 0.2
    assert prof.sample(prof.duration / 2)[1] == pytest.approx(-prof.v_peak)
    assert prof.sample(prof.duration)[0] == pytest.approx(-0.01)


def test_controller_reaches_the_target_on_a_lagging_servo() -> None:
    plant = plant_from_modal(robot_model())
    step = simulate_step(plant, TrapezoidController(0.2, 2.0), 0.3, 3.0, 1 / 125)
    assert abs(step.position[-1] - 0.3) < 1e-4
    assert np.max(np.abs(step.command)) <= 0.2
    with pytest.raises(ValueError, match="a_max"):
        TrapezoidController(0.2, 0.0)
