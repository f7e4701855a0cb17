"""Reference design plants of SPEC 4 and a UR5-like axis, for tests, benchmarks and examples."""

from __future__ import annotations

import math

from controlcore.identification.modal import ModalModel
from controlcore.identification.step_fit import StepFit

# The dissertation's simulation model, PT2 + Pade(1): K = 1.0042, t_d = 0.0331 s, with the
# printed pair "T = 1.1234, d = 0.03006" read as damping 1.1234 and time constant 0.03006 s.
# Read literally (a 0.89 rad/s servo with 3 % damping) a 1 m move with |u| <= 2 m/s could not
# settle in the reported ~0.8 s (the velocity alone needs seconds to rise), and the LMIs are
# feasible only for decay rates below 0.1/s; with the swapped reading the poles are -20, -54
# (servo) and -60 (delay), the decay rate reaches ~20/s and the 1 m step settles in ~0.65 s.
REFERENCE = StepFit(gain=1.0042, time_constant=0.03006, damping=1.1234, delay=0.0331, loss=0.0)
REFERENCE_BOX = (1.0, 2.0, 10.0, 100.0)  # [m, m/s, m/s^2, m/s^3]

# a UR5-like axis: 8 Hz, damping 0.6 velocity servo, 4 cycles of delay at 125 Hz as Pade(1)
ROBOT = StepFit(gain=1.0, time_constant=1.0 / (2.0 * math.pi * 8.0), damping=0.6, delay=0.032,
                loss=0.0)  # fmt: skip
ROBOT_BOX = (0.3, 0.2, 10.0, 100.0)


def reference_model() -> ModalModel:
    return REFERENCE.modal()


def robot_model() -> ModalModel:
    return ROBOT.modal()
