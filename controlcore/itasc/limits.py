"""Speed limits on task rates: uniform scaling keeps the direction of motion.

(The joint limits of the whole command are applied in ``kernel.resolve``.)
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


@dataclass(frozen=True)
class Scaled:
    value: Vector
    scale: float  # factor in (0, 1] applied to the whole vector; 1 = limit not active


def scale_twist(twist: Vector, max_linear: float, max_angular: float) -> Scaled:
    """Cartesian speed limit: scale a twist [v; w] (shape (6,)) so that ``|v| <= max_linear``
    [m/s] and ``|w| <= max_angular`` [rad/s]."""
    v, w = twist[:3], twist[3:]
    ratio = max(math.sqrt(float(v @ v)) / max_linear, math.sqrt(float(w @ w)) / max_angular)
    if ratio <= 1.0:
        return Scaled(twist, 1.0)
    return Scaled(twist / ratio, 1.0 / ratio)
