"""The controller interface: ``reset()`` at skill entry, ``update()`` every tick."""

from __future__ import annotations

from typing import Protocol

import numpy as np
from numpy.typing import NDArray

Vector = NDArray[np.float64]


class Controller(Protocol):
    def reset(self) -> None: ...

    def update(self, measurement: Vector, reference: Vector, dt: float) -> Vector:
        """Feature rate to command, shape like ``reference``; ``dt``: control period [s]."""
        ...
