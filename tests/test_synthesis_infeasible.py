"""Inputs without a certified controller give typed errors naming what to relax."""

from __future__ import annotations

import pytest

from controlcore.errors import SynthesisInfeasibleError, SynthesisInputError
from controlcore.synthesis import synthesize
from controlcore.synthesis.reference import REFERENCE_BOX, reference_model


def test_huge_initial_box_with_tiny_speed_names_the_box_or_the_bound() -> None:
    with pytest.raises(SynthesisInfeasibleError) as info:
        synthesize(reference_model(), 1e-3, (100.0, 100.0, 1e3, 1e4), 100.0, 75.0, 125.0,
                   min_delta=0.1)  # fmt: skip
    assert info.value.culprits  # some family, dropped alone, makes it feasible
    assert set(info.value.culprits) <= {"f", "de", "c", "g", "h"}
    assert {"f", "de"} & set(info.value.culprits)
    assert "x0_box" in str(info.value) or "u_max" in str(info.value)


def test_region_that_cannot_hold_names_the_region() -> None:
    # a cone of 0.6 degrees around the real axis left of -0.25/s
    with pytest.raises(SynthesisInfeasibleError) as info:
        synthesize(reference_model(), 2.0, REFERENCE_BOX, 0.5, 0.005, 125.0, min_delta=0.1)
    assert {"g", "h"} <= set(info.value.culprits)
    assert "rho" in str(info.value)


@pytest.mark.parametrize(
    ("kwargs", "field"),
    [
        ({"u_max": 0.0}, "u_max"),
        ({"x0_box": (1.0, 2.0, 10.0)}, "x0_box"),
        ({"x0_box": (1.0, -2.0, 10.0, 100.0)}, "x0_box[1]"),
        ({"rho": -1.0}, "rho"),
        ({"theta_max": float("nan")}, "theta_max"),
        ({"control_rate_hz": 0.0}, "control_rate_hz"),
    ],
)
def test_invalid_inputs_name_the_field(kwargs: dict[str, object], field: str) -> None:
    args: dict[str, object] = {"u_max": 2.0, "x0_box": REFERENCE_BOX, "rho": 100.0,
                               "theta_max": 75.0, "control_rate_hz": 125.0}  # fmt: skip
    args.update(kwargs)
    with pytest.raises(SynthesisInputError) as info:
        synthesize(reference_model(), **args)  # type: ignore[arg-type]
    assert info.value.field == field
