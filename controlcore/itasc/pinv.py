"""Pseudo-inverses from one SVD: damped for task rates, truncated for null-space projectors."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from controlcore.itasc import kernel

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
    max_damping: float  # largest lam_i [same unit as A]


def invert(a: Matrix, damping: float, eps: float, rank_tol: float = 1e-10) -> Inverse:
    """Damped and truncated inverses of ``a`` (m x n), see :class:`Inverse`.

    damping: lam, the damping at a singular value of 0; eps: singular value below which damping
    starts (``eps = inf`` damps every direction uniformly, the classic damped least squares);
    rank_tol: singular values below ``rank_tol * max(1, s_max)`` count as zero.
    """
    return Inverse(
        *kernel.damped_inverse(np.ascontiguousarray(a, dtype=float), damping, eps, rank_tol)
    )
