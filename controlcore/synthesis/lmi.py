"""The ARF synthesis LMIs (a)-(h) as an inspectable cvxpy feasibility problem.

Change of variables after Scherer, Gahinet and Chilali (1997), saturation handling after Lens
(2010): symmetric X, Y; Ah (n, n), Bh (n, ny), Ck, Ch (nu, n), Dk, Dh (nu, ny);
``Xc = [[X, I], [I, Y]]``; for every diagonal 0/1 matrix Delta_i (Delta_1 = I)
``Xi_i = [[A X + B C_i, A + B D_i C], [Ah, Y A + Bh C]]`` with ``C_i = Delta_i Ck +
(I - Delta_i) Ch``, ``D_i = Delta_i Dk + (I - Delta_i) Dh``. The decay rate ``delta`` is a
cvxpy Parameter, so a bisection re-solves the compiled problem with new values only.
Strict inequalities hold with the margin ``margin`` (times the identity).
"""

from __future__ import annotations

import itertools
from dataclasses import dataclass, field

import cvxpy as cp
import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.plant import PositionPlant
from controlcore.synthesis.region import PoleRegion

Matrix = NDArray[np.float64]

# constraint families: key -> what they express (and what to relax when they conflict)
FAMILIES: dict[str, str] = {
    "a": "positive Lyapunov matrix (a)",
    "b": "decay rate of the unsaturated loop (b)",
    "c": "stability at the saturation vertices (c)",
    "de": "input bound u_max on the certified ellipsoid (d,e)",
    "f": "initial-state box X0 inside the ellipsoid (f)",
    "g": "pole region half-plane rho (g)",
    "h": "pole region cone theta_max (h)",
}


@dataclass(frozen=True)
class ArfVariables:
    X: cp.Variable
    Y: cp.Variable
    Ah: cp.Variable
    Bh: cp.Variable
    Ck: cp.Variable
    Dk: cp.Variable
    Ch: cp.Variable
    Dh: cp.Variable

    def values(self) -> dict[str, Matrix]:
        out = {}
        for name in ("X", "Y", "Ah", "Bh", "Ck", "Dk", "Ch", "Dh"):
            value = getattr(self, name).value
            if value is None:
                raise ValueError(f"variable {name} has no value; solve the problem first")
            out[name] = np.atleast_2d(np.asarray(value, dtype=float))
        return out


@dataclass(frozen=True)
class ArfProblem:
    """The feasibility problem for one plant (in design coordinates) and region."""

    plant: PositionPlant  # scaled: X0 is the unit box, |u| <= 1
    region: PoleRegion
    delta: cp.Parameter  # decay rate [1/s]
    variables: ArfVariables
    families: dict[str, list[cp.Constraint]]
    problem: cp.Problem
    margin: float  # of the strict LMIs
    # one copy of the problem per solver: cvxpy caches only the last solver's compilation, so
    # alternating solvers on one Problem would recompile at every step
    copies: dict[str, cp.Problem] = field(default_factory=dict)

    def for_solver(self, solver: str) -> cp.Problem:
        """The problem to hand to ``solver`` (the first solver gets ``problem`` itself)."""
        if not self.copies:
            self.copies[solver] = self.problem
        if solver not in self.copies:
            self.copies[solver] = cp.Problem(self.problem.objective, self.problem.constraints)
        return self.copies[solver]

    def without(self, dropped: set[str]) -> cp.Problem:
        """A copy of the problem without the constraint families ``dropped`` (keys of
        FAMILIES), for finding which family makes it infeasible."""
        kept = [c for key, cons in self.families.items() if key not in dropped for c in cons]
        return cp.Problem(cp.Minimize(0), kept)


def _sym(m: cp.Expression) -> cp.Expression:
    return (m + m.T) / 2.0


def _xi(p: PositionPlant, v: ArfVariables, c_i: cp.Expression, d_i: cp.Expression) -> cp.Expression:
    A, B, C = p.A, p.B, p.C
    return cp.bmat([[A @ v.X + B @ c_i, A + B @ d_i @ C], [v.Ah, v.Y @ A + v.Bh @ C]])


def build_arf_problem(
    plant: PositionPlant,
    region: PoleRegion,
    *,
    box: Matrix,
    margin: float = 1e-6,
) -> ArfProblem:
    """Build (not solve) the LMIs (a)-(h) for ``plant`` in design coordinates (the input
    bound is 1 there); ``box``: the half-widths (n,) of the initial-state box in these
    coordinates, constraint (f) holds at its vertices."""
    n, nu = plant.order, plant.B.shape[1]
    ny = plant.C.shape[0]
    v = ArfVariables(
        X=cp.Variable((n, n), symmetric=True, name="X"),
        Y=cp.Variable((n, n), symmetric=True, name="Y"),
        Ah=cp.Variable((n, n), name="Ah"),
        Bh=cp.Variable((n, ny), name="Bh"),
        Ck=cp.Variable((nu, n), name="Ck"),
        Dk=cp.Variable((nu, ny), name="Dk"),
        Ch=cp.Variable((nu, n), name="Ch"),
        Dh=cp.Variable((nu, ny), name="Dh"),
    )
    delta = cp.Parameter(nonneg=True, name="delta", value=1.0)
    eye2 = np.eye(2 * n)
    xc = cp.bmat([[v.X, np.eye(n)], [np.eye(n), v.Y]])
    # saturation vertices: all diagonal 0/1 matrices, the identity first
    vertices = [np.diag(d) for d in itertools.product((1.0, 0.0), repeat=nu)]
    xis = [
        _xi(plant, v, d @ v.Ck + (np.eye(nu) - d) @ v.Ch, d @ v.Dk + (np.eye(nu) - d) @ v.Dh)
        for d in vertices
    ]
    he1 = xis[0] + xis[0].T
    s, c = np.sin(region.half_angle), np.cos(region.half_angle)
    skew = c * (xis[0] - xis[0].T)
    families: dict[str, list[cp.Constraint]] = {
        "a": [_sym(xc) >> margin * eye2],
        "b": [_sym(he1 + 2.0 * delta * xc) << -margin * eye2],
        "c": [_sym(xi + xi.T) << -margin * eye2 for xi in xis[1:]],
        "de": [],
        "f": [],
        "g": [_sym(he1 + region.rho * xc) >> 0],
        "h": [_sym(cp.bmat([[s * he1, skew], [-skew, s * he1]])) << -margin * np.eye(4 * n)],
    }
    h_rows = cp.hstack([v.Ch, v.Dh @ plant.C])  # (nu, 2n)
    for j in range(nu):
        h_j = h_rows[j : j + 1, :]
        block = cp.bmat([[xc, h_j.T], [h_j, np.array([[1.0]])]])
        families["de"].append(_sym(block) >> 0)
    half = np.asarray(box, dtype=float)
    for corner in itertools.product((-1.0, 1.0), repeat=n - 1):  # x0 and -x0 give the same
        x0 = np.array((1.0, *corner)) * half
        families["f"].append(x0 @ v.Y @ x0 <= 1.0)
    constraints = [con for cons in families.values() for con in cons]
    problem = cp.Problem(cp.Minimize(0), constraints)
    return ArfProblem(plant, region, delta, v, families, problem, margin)
