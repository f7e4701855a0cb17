"""The closed-loop pole region of the synthesis: a half plane and a cone.

``rho``: every closed-loop pole has ``Re(lambda) >= -rho / 2`` (LMI (g)). The cone (LMI (h))
has the half-angle ``t`` around the negative real axis with ``tan(t) = theta_max / rho``, the
dissertation's convention: its ``theta`` is ``tan(t)`` and ``theta_max = rho * theta``
(e.g. rho = 100, theta_max = 75: |Im| <= 0.75 |Re|, t = 36.9 degrees).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.errors import SynthesisInputError


@dataclass(frozen=True)
class PoleRegion:
    rho: float  # [1/s], Re(lambda) >= -rho / 2
    theta_max: float  # [1/s], tan(half-angle) = theta_max / rho

    def __post_init__(self) -> None:
        if not (math.isfinite(self.rho) and self.rho > 0.0):
            raise SynthesisInputError("rho", f"must be a positive number [1/s], got {self.rho}")
        if not (math.isfinite(self.theta_max) and self.theta_max > 0.0):
            raise SynthesisInputError(
                "theta_max", f"must be a positive number [1/s], got {self.theta_max}"
            )

    @property
    def cone_tan(self) -> float:
        """tan of the cone half-angle: the largest |Im| / |Re| allowed."""
        return self.theta_max / self.rho

    @property
    def half_angle(self) -> float:
        """The cone half-angle t [rad]."""
        return math.atan(self.cone_tan)

    def violations(
        self, poles: NDArray[np.complex128], decay: float, tol: float = 1e-6
    ) -> list[str]:
        """The reasons why ``poles`` are not in the region with decay rate ``decay`` [1/s]
        (empty when they are). ``tol`` is relative to the pole magnitude."""
        out = []
        for p in poles:
            slack = tol * max(1.0, abs(p))
            if p.real > -decay + slack:
                out.append(f"pole {p:.4g} decays slower than {decay:.4g}/s")
            if p.real < -self.rho / 2.0 - slack:
                out.append(f"pole {p:.4g} lies left of -rho/2 = {-self.rho / 2.0:.4g}")
            if abs(p.imag) > self.cone_tan * abs(p.real) + slack:
                out.append(f"pole {p:.4g} lies outside the cone |Im| <= {self.cone_tan:.4g} |Re|")
        return out
