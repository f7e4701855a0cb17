"""Reconstruction identities of the change of variables, on random data."""

from __future__ import annotations

import numpy as np

from controlcore.synthesis.plant import PositionPlant, integrate_velocity_model
from controlcore.synthesis.reconstruction import pi_matrices, reconstruct

Matrix = np.ndarray


def random_case(seed: int) -> tuple[PositionPlant, dict[str, Matrix]]:
    rng = np.random.default_rng(seed)
    m = 3
    plant = integrate_velocity_model(rng.normal(size=(m, m)) - 2 * np.eye(m), rng.normal(size=m),
                                     rng.normal(size=m))  # fmt: skip
    n = m + 1
    q = rng.normal(size=(n, n))
    X = q @ q.T + np.eye(n)
    q = rng.normal(size=(n, n))
    Y = q @ q.T + np.eye(n)
    values = {"X": X, "Y": Y, "Ah": rng.normal(size=(n, n)), "Bh": rng.normal(size=(n, 1)),
              "Ck": rng.normal(size=(1, n)), "Dk": rng.normal(size=(1, 1)),
              "Ch": rng.normal(size=(1, n)), "Dh": rng.normal(size=(1, 1))}  # fmt: skip
    return plant, values


def xi(plant: PositionPlant, v: dict[str, Matrix], c: Matrix, d: Matrix) -> Matrix:
    A, B, C = plant.A, plant.B, plant.C
    return np.block([[A @ v["X"] + B @ c, A + B @ d @ C], [v["Ah"], v["Y"] @ A + v["Bh"] @ C]])


def test_factorization_and_saturation_row_identities_hold() -> None:
    for seed in range(5):
        plant, v = random_case(seed)
        rec = reconstruct(plant, v)
        n = plant.order
        assert np.allclose(rec.M @ rec.N.T, np.eye(n) - v["X"] @ v["Y"], atol=1e-9, rtol=0)
        residual = v["Y"] @ plant.B + rec.N @ rec.controller.E_K
        assert np.max(np.abs(residual)) < 1e-9 * max(1.0, np.max(np.abs(v["Y"] @ plant.B)))


def test_closed_loop_maps_to_the_lmi_matrices_at_every_vertex() -> None:
    for seed in range(5):
        plant, v = random_case(seed)
        rec = reconstruct(plant, v)
        pi_1, pi_2 = pi_matrices(v["X"], v["Y"], rec.M, rec.N)
        n = plant.order
        xc = np.block([[v["X"], np.eye(n)], [np.eye(n), v["Y"]]])
        assert np.allclose(pi_1.T @ rec.P @ pi_1, xc, atol=1e-8 * np.max(np.abs(xc)))
        for delta, (c, d) in (
            (np.eye(1), (v["Ck"], v["Dk"])),
            (np.zeros((1, 1)), (v["Ch"], v["Dh"])),
        ):
            expected = xi(plant, v, c, d)
            got = pi_2.T @ rec.controller.closed_loop(plant, delta) @ pi_1
            assert np.allclose(got, expected, atol=1e-9 * max(1.0, np.max(np.abs(expected))))
