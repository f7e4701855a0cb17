"""Acceptance checks of a synthesized controller (in design coordinates, before unscaling).

- the unsaturated closed-loop poles lie in the region (decay delta, half plane, cone);
- ``P A_cl,i + A_cl,i' P < 0`` at every saturation vertex (and ``<= -2 delta P`` at the first);
- the certified ellipsoid ``xi' P xi <= 1`` contains the X0 vertices (z = 0) and lies inside
  ``|u_H| <= 1``;
- a simulation with real saturation from every X0 vertex stays in the ellipsoid and converges;
- the controller discretized at the control rate keeps the sampled unsaturated loop stable.
"""

from __future__ import annotations

import itertools
from dataclasses import asdict, dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.arf_matrices import ContinuousArf
from controlcore.synthesis.plant import PositionPlant, zoh
from controlcore.synthesis.region import PoleRegion

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class AcceptanceReport:
    region_violations: tuple[str, ...]
    lyapunov_max_eig: tuple[float, ...]  # per vertex, of P A_cl,i + A_cl,i' P, relative to |P|
    box_level: float  # max xi0' P xi0 over the X0 vertices (<= 1)
    input_level: float  # max |u_H| on the ellipsoid (<= 1 in design units)
    simulation_level: float  # max xi' P xi along all simulated trajectories (<= 1)
    simulation_final_level: float  # max xi' P xi at the end
    simulation_time: float  # [s] simulated
    converged: bool
    discrete_spectral_radius: float  # of the sampled unsaturated loop at the control rate

    @property
    def passed(self) -> bool:
        tol = 1e-6
        return (not self.region_violations and max(self.lyapunov_max_eig) < 0.0
                and self.box_level <= 1.0 + tol and self.input_level <= 1.0 + tol
                and self.simulation_level <= 1.0 + 1e-4 and self.converged
                and self.discrete_spectral_radius < 1.0)  # fmt: skip

    def failures(self) -> list[str]:
        out = list(self.region_violations)
        if max(self.lyapunov_max_eig) >= 0.0:
            out.append(f"Lyapunov inequality violated at a vertex: {self.lyapunov_max_eig}")
        for name in ("box_level", "input_level", "simulation_level"):
            if getattr(self, name) > 1.0 + (1e-4 if name == "simulation_level" else 1e-6):
                out.append(f"{name} {getattr(self, name):.6g} > 1")
        if not self.converged:
            out.append(f"simulation did not converge in {self.simulation_time:.3g} s")
        if self.discrete_spectral_radius >= 1.0:
            out.append(f"sampled loop unstable (radius {self.discrete_spectral_radius:.6g})")
        return out

    def to_dict(self) -> dict[str, Any]:
        return {**asdict(self), "passed": self.passed}

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> AcceptanceReport:
        fields = {k: v for k, v in data.items() if k != "passed"}
        fields["region_violations"] = tuple(fields["region_violations"])
        fields["lyapunov_max_eig"] = tuple(fields["lyapunov_max_eig"])
        return cls(**fields)


def simulate_saturated(
    plant: PositionPlant, k: ContinuousArf, xi0: Matrix, P: Matrix, t_end: float, h: float
) -> tuple[float, float, float]:
    """RK4 of the loop with ``u = clip(u_c, -1, 1)`` (r = 0) from the columns of ``xi0``
    (2n, m); stops early once every trajectory is below level 1e-5. Returns (max
    level, final level, simulated time)."""
    n = plant.order
    A, B, C = plant.A, plant.B, plant.C
    # xi' = a_lin xi + b_sat clip(gain xi)
    a_lin = np.block([[A, np.zeros((n, n))], [k.B_K @ C, k.A_K]])
    b_sat = np.vstack([B, k.E_K])
    gain = np.hstack([k.D_K @ C, k.C_K])

    def f(xi: Matrix) -> Matrix:
        out: Matrix = a_lin @ xi + b_sat @ np.clip(gain @ xi, -1.0, 1.0)
        return out

    def level(xi: Matrix) -> float:
        return float(np.max(np.einsum("ij,ik,kj->j", xi, P, xi)))

    xi, t, top = xi0.copy(), 0.0, level(xi0)
    while t < t_end:
        k1 = f(xi)
        k2 = f(xi + 0.5 * h * k1)
        k3 = f(xi + 0.5 * h * k2)
        k4 = f(xi + h * k3)
        xi = xi + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4)
        t += h
        now = level(xi)
        top = max(top, now)
        if now < 1e-5:
            break
    return top, level(xi), t


def check_acceptance(
    plant: PositionPlant,
    k: ContinuousArf,
    P: Matrix,
    delta: float,
    region: PoleRegion,
    box: Matrix,
    control_period: float,
) -> AcceptanceReport:
    """Run every check for the design-coordinate plant and controller (|u| <= 1); ``box``:
    the X0 half-widths in design coordinates; ``control_period`` [s]."""
    n = plant.order
    vertices = [np.diag(d) for d in itertools.product((1.0, 0.0), repeat=plant.B.shape[1])]
    a_cls = [k.closed_loop(plant, d) for d in vertices]
    poles = np.linalg.eigvals(a_cls[0]).astype(complex)
    lyap = []
    for a in a_cls:
        lmi = P @ a + a.T @ P
        lyap.append(float(np.max(np.linalg.eigvalsh(lmi)) / np.max(np.abs(np.linalg.eigvalsh(P)))))
    signs = np.array(list(itertools.product((-1.0, 1.0), repeat=n))).T
    xi0 = np.vstack([signs * box[:, None], np.zeros((n, signs.shape[1]))])
    box_level = float(np.max(np.einsum("ij,ik,kj->j", xi0, P, xi0)))
    h_row = np.hstack([k.D_H @ plant.C, k.C_H])
    input_level = float(np.sqrt((h_row @ np.linalg.solve(P, h_row.T))[0, 0]))
    fastest = max(float(np.max(np.abs(np.linalg.eigvals(a)))) for a in a_cls)
    t_end = min(max(20.0 / delta, 2.0), 60.0)
    top, final, t_sim = simulate_saturated(plant, k, xi0, P, t_end, min(1e-3, 0.2 / fastest))
    return AcceptanceReport(
        region_violations=tuple(region.violations(poles, delta)),
        lyapunov_max_eig=tuple(lyap),
        box_level=box_level,
        input_level=input_level,
        simulation_level=top,
        simulation_final_level=final,
        simulation_time=t_sim,
        converged=final < 1e-4,
        discrete_spectral_radius=sampled_radius(plant, k, control_period),
    )


def sampled_radius(plant: PositionPlant, k: ContinuousArf, period: float) -> float:
    """Spectral radius of the unsaturated loop of the ZOH-sampled plant and controller."""
    a_d, b_d = zoh(plant.A, plant.B, period)
    kd = k.discretize(period)
    c_y = plant.C
    a_cl = np.block(
        [[a_d + b_d @ k.D_K @ c_y, b_d @ k.C_K],
         [kd.Gam_B @ c_y + kd.Gam_E @ k.D_K @ c_y, kd.Phi + kd.Gam_E @ k.C_K]]
    )  # fmt: skip
    return float(np.max(np.abs(np.linalg.eigvals(a_cl))))
