"""Pseudo-inverses from one SVD: damped for task rates, truncated for null-space projectors."""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray
from scipy.linalg import lapack

Matrix = NDArray[np.float64]


class Inverse(NamedTuple):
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
    starts (``eps = inf`` damps every direction uniformly, the classic damped least squares);
    rank_tol: singular values below ``rank_tol * max(1, s_max)`` count as zero.
    """
    if a.size == 0:
        return Inverse(np.zeros((a.shape[1], a.shape[0])), np.zeros((a.shape[1], 0)), 0.0, 0.0)
    u, s, vt, info = lapack.dgesvd(a, full_matrices=0)  # LAPACK directly: a third the overhead
    if info != 0:
        u, s, vt = np.linalg.svd(a, full_matrices=False)  # raises LinAlgError if it fails too
    s_min = float(s[-1])
    tol = rank_tol * max(1.0, float(s[0]))
    if s_min >= eps and s_min > tol:  # regular: no damping, full rank
        return Inverse((vt.T / s) @ u.T, vt.T, s_min, 0.0)
    lam2 = damping * damping
    if eps == math.inf:
        damp2 = np.full(s.shape, lam2)
    else:
        damp2 = 1.0 - (s / eps) ** 2
        np.maximum(damp2, 0.0, out=damp2)
        damp2 *= lam2
    keep = s > tol  # numerical rank
    gain = np.zeros_like(s)
    gain[keep] = s[keep] / (s[keep] ** 2 + damp2[keep])
    return Inverse((vt.T * gain) @ u.T, vt[keep].T, s_min, math.sqrt(float(damp2.max())))
