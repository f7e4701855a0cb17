"""Rotation logarithm and its Jacobian, compiled: the orientation part of every pose task.

``log3(R)`` is the rotation vector of ``R`` (angle in [0, pi]); ``jlog3(R)`` is the matrix
with ``log3(R exp([d]x)) = log3(R) + jlog3(R) d`` to first order (the inverse right Jacobian
of SO(3)). Both are checked against Pinocchio's ``log3`` / ``Jlog3`` in the tests.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controlcore.itasc._numba_types import Arr

_SMALL = 1e-6  # [rad] below this angle the series of log3 is exact to double precision


@njit(cache=True)
def log3(r: Arr) -> Arr:
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    cos_theta = min(1.0, max(-1.0, 0.5 * (trace - 1.0)))
    axis = np.array([r[2, 1] - r[1, 2], r[0, 2] - r[2, 0], r[1, 0] - r[0, 1]])
    sin_theta = 0.5 * math.sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2])
    theta = math.atan2(sin_theta, cos_theta)  # acos alone loses half the digits near 0
    if theta < _SMALL:
        return 0.5 * (1.0 + theta * theta / 6.0) * axis
    if math.pi - theta > 1e-4:
        return (theta / (2.0 * math.sin(theta))) * axis
    # near pi the antisymmetric part vanishes: take the axis from the diagonal instead
    out = np.zeros(3)
    for i in range(3):
        out[i] = math.sqrt(max(0.0, (r[i, i] - cos_theta) / (1.0 - cos_theta)))
    k = int(np.argmax(out))  # fix the signs relative to the largest component
    for i in range(3):
        if i != k and (r[i, k] + r[k, i]) < 0.0:
            out[i] = -out[i]
    if axis[k] < 0.0:  # keep the sign the antisymmetric part still shows
        out = -out
    return theta * out


@njit(cache=True)
def jlog3(r: Arr) -> Arr:
    w = log3(r)
    theta2 = w[0] * w[0] + w[1] * w[1] + w[2] * w[2]
    hat = np.array([[0.0, -w[2], w[1]], [w[2], 0.0, -w[0]], [-w[1], w[0], 0.0]])
    if theta2 < 1e-6:  # series: the closed form cancels badly for small angles
        coef = 1.0 / 12.0 + theta2 / 720.0 + theta2 * theta2 / 30240.0
    else:
        theta = math.sqrt(theta2)
        coef = 1.0 / theta2 - (1.0 + math.cos(theta)) / (2.0 * theta * math.sin(theta))
    return np.eye(3) + 0.5 * hat + coef * (hat @ hat)


@njit(cache=True)
def pose_feature(
    position: Arr, rotation: Arr, jacobian: Arr, frame_rt: Arr, frame_p: Arr, target_t: Arr
) -> tuple[Arr, Arr]:
    """Value (6,) and Jacobian (6, nv) of the pose feature (see ``features.pose``): position of
    the tool in the object frame, rotation vector of ``E = R_o' R_tool R_d'``."""
    nv = jacobian.shape[1]
    y = np.empty(6)
    y[:3] = frame_rt @ (position - frame_p)
    error = frame_rt @ rotation @ target_t
    y[3:] = log3(error)
    full = np.empty((6, nv))
    full[:3] = frame_rt @ np.ascontiguousarray(jacobian[:3])
    omega = frame_rt @ np.ascontiguousarray(jacobian[3:])
    full[3:] = jlog3(error) @ np.ascontiguousarray(error.T) @ omega
    return y, full
