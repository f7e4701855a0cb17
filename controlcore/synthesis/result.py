"""The result of one synthesis: inputs, controller (continuous and discrete), certificate,
acceptance checks and solve statistics; JSON-serializable through ``to_dict``/``from_dict``."""

from __future__ import annotations

from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.acceptance import AcceptanceReport
from controlcore.synthesis.arf_matrices import ContinuousArf, DiscreteArf
from controlcore.synthesis.bisection import BisectionStep
from controlcore.synthesis.plant import PositionPlant

Matrix = NDArray[np.float64]

FORMAT = "taskbench.arf/1"


@dataclass(frozen=True)
class SolveStats:
    steps: tuple[BisectionStep, ...]
    solver: str  # the solver of the final solution
    stop_reason: str
    wall_time: float  # [s] the whole synthesis (build, bisection, reconstruction, checks)

    def to_dict(self) -> dict[str, Any]:
        return {"steps": [asdict(s) for s in self.steps], "solver": self.solver,
                "stop_reason": self.stop_reason, "wall_time": self.wall_time}  # fmt: skip

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SolveStats:
        steps = tuple(BisectionStep(**s) for s in data["steps"])
        return cls(steps, data["solver"], data["stop_reason"], float(data["wall_time"]))


@dataclass(frozen=True)
class SynthesisResult:
    plant: PositionPlant  # physical coordinates: position [m], input velocity [m/s]
    u_max: float  # [m/s]
    x0_box: tuple[float, ...]  # half-widths: position, velocity, acceleration, jerk ...
    rho: float  # [1/s]
    theta_max: float  # [1/s]
    control_rate_hz: float
    delta: float  # certified decay rate of the unsaturated loop [1/s]
    continuous: ContinuousArf  # physical signals, N_K included
    discrete: DiscreteArf  # at control_rate_hz
    closed_loop_poles: tuple[complex, ...]  # unsaturated loop
    acceptance: AcceptanceReport
    P: Matrix  # (2n, 2n) Lyapunov matrix in design coordinates [x_s; z]
    T: Matrix  # (n, n) design coordinates x_s = T x
    stats: SolveStats

    def to_dict(self) -> dict[str, Any]:
        return {
            "format": FORMAT,
            "plant": self.plant.to_dict(),
            "u_max": self.u_max,
            "x0_box": list(self.x0_box),
            "rho": self.rho,
            "theta_max": self.theta_max,
            "control_rate_hz": self.control_rate_hz,
            "delta": self.delta,
            "continuous": self.continuous.to_dict(),
            "discrete": self.discrete.to_dict(),
            "closed_loop_poles": [[p.real, p.imag] for p in self.closed_loop_poles],
            "acceptance": self.acceptance.to_dict(),
            "P": self.P.tolist(),
            "T": self.T.tolist(),
            "stats": self.stats.to_dict(),
        }

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> SynthesisResult:
        if data.get("format") != FORMAT:
            raise ValueError(f"not a synthesis result of format {FORMAT}: {data.get('format')!r}")
        return cls(
            plant=PositionPlant.from_dict(data["plant"]),
            u_max=float(data["u_max"]),
            x0_box=tuple(float(v) for v in data["x0_box"]),
            rho=float(data["rho"]),
            theta_max=float(data["theta_max"]),
            control_rate_hz=float(data["control_rate_hz"]),
            delta=float(data["delta"]),
            continuous=ContinuousArf.from_dict(data["continuous"]),
            discrete=DiscreteArf.from_dict(data["discrete"]),
            closed_loop_poles=tuple(complex(re, im) for re, im in data["closed_loop_poles"]),
            acceptance=AcceptanceReport.from_dict(data["acceptance"]),
            P=np.array(data["P"], dtype=float),
            T=np.array(data["T"], dtype=float),
            stats=SolveStats.from_dict(data["stats"]),
        )
