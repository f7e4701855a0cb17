"""The straight-line wrapper: the one-axis controller sees progress along the line from the
entry position to the target; off the line and in orientation the pose is held."""

from __future__ import annotations

import numpy as np
import pytest

from controlcore.controllers.line import StraightLineController
from controlcore.controllers.proportional import ProportionalController


def test_progress_along_the_line_is_what_the_axis_controller_sees() -> None:
    line = StraightLineController(ProportionalController(2.0), gain=1.0)
    start = np.array([0.0, 0.0, 0.5, 0.0, 0.0, 0.0])
    target = np.array([0.3, 0.4, 0.5, 0.0, 0.0, 0.0])  # 0.5 m away along (0.6, 0.8, 0)
    rate = line.update(start, target, 0.008)
    assert rate[:3] == pytest.approx(2.0 * 0.5 * np.array([0.6, 0.8, 0.0]))
    halfway = start.copy()
    halfway[:3] += 0.25 * np.array([0.6, 0.8, 0.0])
    halfway[2] += 0.01  # 1 cm off the line
    halfway[3:] = [0.02, 0.0, -0.01]  # and turned a little
    rate = line.update(halfway, target, 0.008)
    assert rate[:3] == pytest.approx(2.0 * 0.25 * np.array([0.6, 0.8, 0.0]) + [0.0, 0.0, -0.01])
    assert rate[3:] == pytest.approx([-0.02, 0.0, 0.01])


def test_a_new_target_plans_a_new_line_and_no_distance_holds() -> None:
    line = StraightLineController(ProportionalController(1.0), gain=3.0)
    here = np.zeros(6)
    assert line.update(here, np.zeros(6), 0.008) == pytest.approx(np.zeros(6))
    target = np.array([0.0, 0.0, -0.2, 0.0, 0.0, 0.0])
    assert line.update(here, target, 0.008)[:3] == pytest.approx([0.0, 0.0, -0.2])
    with pytest.raises(ValueError, match="gain"):
        StraightLineController(ProportionalController(1.0), gain=-1.0)
