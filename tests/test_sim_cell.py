"""The MuJoCo cell behaves like the robot its profile describes."""

from __future__ import annotations

import math

import numpy as np
import pytest
from pydantic import ValidationError

from controlcore.errors import ConfigurationError
from controlcore.sim import CellSpec, SimCell
from tests.conftest import robot

TEST_JOINT = 1  # shoulder / second joint: the heaviest, the hardest to track


def second_order_step(t: np.ndarray, wn: float, zeta: float) -> np.ndarray:
    """Unit step response of wn^2 / (s^2 + 2 zeta wn s + wn^2) (zeta < 1)."""
    wd = wn * math.sqrt(1.0 - zeta**2)
    decay = np.exp(-zeta * wn * t)
    return 1.0 - decay * (np.cos(wd * t) + zeta / math.sqrt(1.0 - zeta**2) * np.sin(wd * t))


def velocity_step(name: str, speed: float, cycles: int) -> tuple[SimCell, np.ndarray]:
    profile, description = robot(name)
    cell = SimCell(profile, description)
    command = np.zeros(cell.nq)
    command[TEST_JOINT] = speed
    measured = np.array([cell.step(command).qd[TEST_JOINT] for _ in range(cycles)])
    return cell, measured


def test_a_command_shows_in_the_feedback_after_both_delays(robot_name: str) -> None:
    cell, measured = velocity_step(robot_name, 0.2, 20)
    latency = cell.profile.command_delay_cycles + cell.profile.feedback_delay_cycles
    assert np.all(np.abs(measured[:latency]) < 1e-6)
    assert abs(measured[latency]) > 1e-4


@pytest.mark.parametrize("name", ["ur5", "panda"])
def test_velocity_servo_tracks_with_the_profile_lag(name: str) -> None:
    profile, _ = robot(name)
    speed = 0.2
    T = profile.control_period
    cycles = int(1.0 / T)
    _, measured = velocity_step(name, speed, cycles)
    latency = profile.command_delay_cycles + profile.feedback_delay_cycles
    # sample k of the feedback was taken (k - latency + 1) periods after the command was applied
    t = (np.arange(cycles) - latency + 1) * T
    wn = 2 * math.pi * profile.servo.bandwidth_hz
    expected = np.where(
        t > 0, speed * second_order_step(np.maximum(t, 0.0), wn, profile.servo.damping), 0.0
    )
    assert np.max(np.abs(measured - expected)) < 0.05 * speed


def test_position_interface_reaches_the_commanded_velocity() -> None:
    profile, _ = robot("xarm7")
    speed = 0.2
    _, measured = velocity_step("xarm7", speed, int(0.5 / profile.control_period))
    assert abs(measured[-1] - speed) < 0.02 * speed


def test_sensor_at_rest_measures_the_tool_weight(robot_name: str) -> None:
    profile, description = robot(robot_name)
    cell = SimCell(profile, description)
    wrench = np.mean([cell.step(np.zeros(cell.nq)).wrench for _ in range(200)], axis=0)
    # the tool points down, so gravity pulls along the sensor's +z axis; the raw reading
    # carries the sensor's bias on top
    noise = profile.ft_sensor.noise_force / math.sqrt(200)
    expected = np.array([0.0, 0.0, profile.tool.mass * 9.81]) + profile.ft_sensor.bias[:3]
    np.testing.assert_allclose(wrench[:3], expected, atol=0.05 + 5 * noise)


def test_physics_must_run_at_least_at_one_kilohertz() -> None:
    with pytest.raises(ValidationError, match="physics_dt"):
        CellSpec(physics_dt=0.002)


def test_control_period_must_be_a_multiple_of_the_physics_step() -> None:
    profile, description = robot("ur5")
    with pytest.raises(ConfigurationError, match="not a whole multiple"):
        SimCell(profile, description, CellSpec(physics_dt=0.0003))


def test_same_seed_gives_the_same_sensor_noise() -> None:
    profile, description = robot("xarm7")
    a, b = SimCell(profile, description), SimCell(profile, description)
    zero = np.zeros(a.nq)
    for _ in range(5):
        np.testing.assert_array_equal(a.step(zero).wrench, b.step(zero).wrench)
