"""From the LMI variables back to the controller (Scherer/Gahinet/Chilali change of variables).

``M N' = I - X Y`` is split by an SVD (``U S V'``: ``M = U S^1/2``, ``N = V S^1/2``, balanced);
then ``D_K = Dk``, ``C_K = (Ck - D_K C X) M^-T``, ``B_K = N^-1 Bh``,
``A_K = N^-1 (Ah - Y A X) M^-T - B_K C X M^-T``, ``E_K = -N^-1 Y B`` (so ``Y B + N E_K = 0``:
the saturation does not enter the transformed controller row), ``C_H = (Ch - D_H C X) M^-T``,
``D_H = Dh``. The Lyapunov matrix is ``P = Pi_2 Pi_1^-1`` with ``Pi_1 = [[X, I], [M', 0]]``,
``Pi_2 = [[I, Y], [0, N']]``; ``Pi_1' P Pi_1 = Xc`` and ``Pi_2' A_cl,i Pi_1 = Xi_i``.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from controlcore.synthesis.arf_matrices import ContinuousArf
from controlcore.synthesis.plant import PositionPlant

Matrix = NDArray[np.float64]


@dataclass(frozen=True)
class Reconstruction:
    controller: ContinuousArf  # in the plant's coordinates and signals, N_K = 0
    P: Matrix  # (2n, 2n) Lyapunov matrix of [x; z]; the certified set is xi' P xi <= 1
    M: Matrix  # (n, n)
    N: Matrix  # (n, n)


def pi_matrices(X: Matrix, Y: Matrix, M: Matrix, N: Matrix) -> tuple[Matrix, Matrix]:
    """``Pi_1 = [[X, I], [M', 0]]``, ``Pi_2 = [[I, Y], [0, N']]``, each (2n, 2n)."""
    n, zero = X.shape[0], np.zeros_like(X)
    return np.block([[X, np.eye(n)], [M.T, zero]]), np.block([[np.eye(n), Y], [zero, N.T]])


def factor_coupling(X: Matrix, Y: Matrix) -> tuple[Matrix, Matrix]:
    """M, N with ``M N' = I - X Y``, balanced by an SVD."""
    u, s, vt = np.linalg.svd(np.eye(X.shape[0]) - X @ Y)
    root = np.sqrt(s)
    return u * root, vt.T * root


def reconstruct(plant: PositionPlant, values: dict[str, Matrix]) -> Reconstruction:
    """The controller and Lyapunov matrix of a feasible point ``values`` (X, Y, Ah, Bh, Ck, Dk,
    Ch, Dh) of the LMIs for ``plant``."""
    X = (values["X"] + values["X"].T) / 2.0
    Y = (values["Y"] + values["Y"].T) / 2.0
    A, B, C = plant.A, plant.B, plant.C
    M, N = factor_coupling(X, Y)
    m_inv_t = np.linalg.inv(M).T
    n_inv = np.linalg.inv(N)
    d_k, d_h = values["Dk"], values["Dh"]
    b_k = n_inv @ values["Bh"]
    controller = ContinuousArf(
        A_K=n_inv @ (values["Ah"] - Y @ A @ X) @ m_inv_t - b_k @ C @ X @ m_inv_t,
        B_K=b_k,
        C_K=(values["Ck"] - d_k @ C @ X) @ m_inv_t,
        D_K=d_k,
        E_K=-n_inv @ Y @ B,
        C_H=(values["Ch"] - d_h @ C @ X) @ m_inv_t,
        D_H=d_h,
    )
    pi_1, pi_2 = pi_matrices(X, Y, M, N)
    P = np.linalg.solve(pi_1.T, pi_2.T).T  # P = Pi_2 Pi_1^-1
    return Reconstruction(controller, (P + P.T) / 2.0, M, N)
