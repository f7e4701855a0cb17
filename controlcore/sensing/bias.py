"""Sensor bias removal (taring): the reading of an unloaded tool, less its weight, is the bias."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from numpy.typing import NDArray

from controlcore.sensing.tool_gravity import ToolGravity

Vector = NDArray[np.float64]


def estimate_bias(
    wrenches: Sequence[Vector], rotations: Sequence[Vector], gravity: ToolGravity
) -> Vector:
    """Mean of ``wrench - weight`` over samples taken in free space, at rest (6,).

    wrenches: raw sensor readings (6,) each; rotations: the sensor's orientation (3, 3) at
    each sample, world from sensor."""
    if not wrenches or len(wrenches) != len(rotations):
        raise ValueError("taring needs as many orientations as readings, and at least one")
    residual = [w - gravity.wrench(r) for w, r in zip(wrenches, rotations, strict=True)]
    return np.mean(residual, axis=0)
