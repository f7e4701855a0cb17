"""Pseudo-inverses from one SVD: damped for task rates, truncated for null-space projectors."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class Inverse:
    """Both inverses of a matrix ``A`` (m x n) and what the damping did.

    ``damped``: ``V diag(s / (s^2 + lam_i^2)) U'`` with ``lam_i^2 = (1 - (s_i/eps)^2) lam^2`` for
    ``s_i < eps`` (0 otherwise), so only directions near a singularity are damped.
    ``range_basis``: right singular vectors whose singular value exceeds the rank tolerance;
    ``V_r V_r'`` is the orthogonal projector onto the row space of ``A`` (idempotent).
    """

    damped: Matrix  # shape (n, m)
    range_basis: Matrix  # shape (n, r)
    min_singular_value: float
    max_damping: float  # largest lam_i applied [same unit as A]


def invert(a: Matrix, damping: float, eps: float, rank_tol: float = 1e-10) -> Inverse:
    """Damped and truncated inverses of ``a`` (m x n), see :class:`Inverse`.

    damping: lam, the damping at a singular value of 0; eps: singular value below which damping
    starts (``eps = inf`` damps every direction uniformly, the classic damped least squares).
    """
    if a.size == 0:
        return Inverse(np.zeros((a.shape[1], a.shape[0])), np.zeros((a.shape[1], 0)), 0.0, 0.0)
    u, s, vt, info = lapack.dgesvd(a, full_matrices=0)  # LAPACK directly: a third the overhead
    if info != 0:
        u, s, vt = np.linalg.svd(a, full_matrices=False)  # raises LinAlgError if it fails too
    lam2 = damping * damping
    if eps == math.inf:
        damp2 = np.full(s.shape, lam2)
    else:
        damp2 = 1.0 - (s / eps) ** 2
        np.maximum(damp2, 0.0, out=damp2)
        damp2 *= lam2
    keep = s > rank_tol * max(1.0, float(s[0]))  # numerical rank
    gain = s / (s * s + damp2 + ~keep)  # the added 1 only guards the dropped directions
    gain[~keep] = 0.0
    return Inverse(
        damped=(vt.T * gain) @ u.T,
        range_basis=vt[keep].T,
        min_singular_value=float(s[-1]),
        max_damping=math.sqrt(float(damp2.max())),
    )
