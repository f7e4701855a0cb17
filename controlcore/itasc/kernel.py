"""The numerical core of the solver, compiled with numba: it runs in every control tick.

Tasks arrive stacked: ``psi`` (M, nv), ``rate`` (M,), ``weight`` (M,), with ``level_start``
(L + 1,) and ``task_start`` (T + 1,) the first row of every level and task. The Python classes
in ``solver``, ``pinv`` and ``resolver`` only stack tasks and name the results.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from controlcore.itasc._numba_types import Arr, IArr


@njit(cache=True)
def damped_inverse(
    a: Arr, damping: float, eps: float, rank_tol: float
) -> tuple[Arr, Arr, float, float]:
    """Damped inverse (n, m) and row-space basis (n, r) of ``a`` (m, n) from one SVD, the
    smallest singular value and the largest damping applied.

    damped: ``V diag(s / (s^2 + lam_i^2)) U'`` with ``lam_i^2 = (1 - (s_i/eps)^2) lam^2`` for
    ``s_i < eps`` (0 otherwise, so only directions near a singularity are damped; ``eps = inf``
    damps all, the classic damped least squares); directions with ``s_i`` below
    ``rank_tol * max(1, s_max)`` are dropped. basis: the kept right singular vectors ``V_r``;
    ``V_r V_r'`` is the orthogonal projector onto the row space (idempotent)."""
    m, n = a.shape
    k = min(m, n)
    if k == 0:
        return np.zeros((n, m)), np.zeros((n, 0)), 0.0, 0.0
    if m == 1:  # one row: its SVD is its norm and direction
        norm = math.sqrt(np.sum(a * a))
        u = np.ones((1, 1))
        s = np.array([norm])
        vt = a / norm if norm > 0.0 else np.zeros((1, n))
    else:
        u, s, vt = np.linalg.svd(a, full_matrices=False)
    tol = rank_tol * max(1.0, s[0])
    lam2 = damping * damping
    gain = np.zeros(k)
    rank = 0
    max_damp2 = 0.0
    for i in range(k):
        if eps == math.inf:
            d2 = lam2
        elif s[i] < eps:
            d2 = (1.0 - (s[i] / eps) ** 2) * lam2
        else:
            d2 = 0.0
        if s[i] > tol:  # directions below the rank tolerance are dropped, not damped
            gain[i] = s[i] / (s[i] * s[i] + d2)
            max_damp2 = max(max_damp2, d2)
            rank += 1
    v = np.ascontiguousarray(vt.T)
    damped = (v * gain) @ np.ascontiguousarray(u.T)
    return damped, np.ascontiguousarray(v[:, :rank]), s[k - 1], math.sqrt(max_damp2)


@njit(cache=True)
def solve_levels(
    psi: Arr,
    rate: Arr,
    weight: Arr,
    level_start: IArr,
    posture: Arr,
    use_posture: bool,
    damping: float,
    eps: float,
    rank_tol: float,
) -> tuple[Arr, Arr, Arr, Arr]:
    """Recursive null-space projection over the levels; returns the tasks' qd (nv,), the
    posture term projected into the last null space (nv,; zero without posture), and per
    level the smallest singular value and the largest damping."""
    nv = psi.shape[1]
    levels = level_start.shape[0] - 1
    qd = np.zeros(nv)
    projector = np.eye(nv)
    s_min = np.zeros(levels)
    damp = np.zeros(levels)
    for level in range(levels):
        a0, a1 = level_start[level], level_start[level + 1]
        p = psi[a0:a1]
        w = weight[a0:a1]
        a = (p @ projector) * w.reshape(-1, 1) if level > 0 else p * w.reshape(-1, 1)
        inverse, basis, s_min[level], damp[level] = damped_inverse(a, damping, eps, rank_tol)
        qd = qd + inverse @ (w * (rate[a0:a1] - p @ qd))
        if level < levels - 1 or use_posture:
            projector = projector - basis @ np.ascontiguousarray(basis.T)
    null_posture = projector @ posture if use_posture else np.zeros(nv)
    return qd, null_posture, s_min, damp


@njit(cache=True)
def residuals(psi: Arr, rate: Arr, qd: Arr, starts: IArr) -> Arr:
    """``|psi qd - rate|`` over each row block ``starts[i]:starts[i + 1]``."""
    r = psi @ qd - rate
    out = np.zeros(starts.shape[0] - 1)
    for i in range(out.shape[0]):
        acc = 0.0
        for j in range(starts[i], starts[i + 1]):
            acc += r[j] * r[j]
        out[i] = math.sqrt(acc)
    return out


@njit(cache=True)
def joint_rate_bounds(q: Arr, lower: Arr, upper: Arr, horizon: float) -> tuple[Arr, Arr]:
    """Largest joint rates down (<= 0) and up (>= 0) that stay inside [lower, upper] for
    ``horizon`` seconds."""
    low = np.minimum(lower - q, 0.0) / horizon
    high = np.maximum(upper - q, 0.0) / horizon
    return low, high


@njit(cache=True)
def resolve(
    psi: Arr,
    rate: Arr,
    weight: Arr,
    level_start: IArr,
    task_start: IArr,
    posture: Arr,
    use_posture: bool,
    damping: float,
    eps: float,
    rank_tol: float,
    q: Arr,
    lower: Arr,
    upper: Arr,
    horizon: float,
    tool_linear_jacobian: Arr,
    max_tool_speed: float,
    velocity_limits: Arr,
) -> tuple[Arr, Arr, Arr, Arr, Arr, float, float, Arr, int]:
    """Solve, guard joints that would leave [lower, upper] within ``horizon`` (a guard level
    on top, re-solved until no new joint needs it), then scale uniformly for the tool speed
    and the joint velocity limits.

    Returns qd, the residuals of the levels and of the tasks before scaling, per-level smallest
    singular value and damping (guard level excluded), the speed and joint scale factors, and
    the guarded joints as 0/1 flags and their count."""
    nv = psi.shape[1]
    tasks_qd, null_posture, s_min, damp = solve_levels(
        psi, rate, weight, level_start, posture, use_posture, damping, eps, rank_tol
    )
    qd = tasks_qd + null_posture
    low, high = joint_rate_bounds(q, lower, upper, horizon)
    guarded = np.zeros(nv)
    for _ in range(nv):
        new = 0
        for i in range(nv):
            if guarded[i] == 0.0 and (qd[i] < low[i] - 1e-12 or qd[i] > high[i] + 1e-12):
                guarded[i] = 1.0
                new += 1
        if new == 0:
            break
        rows = int(guarded.sum())
        m = psi.shape[0]
        g_psi = np.zeros((rows + m, nv))
        g_rate = np.zeros(rows + m)
        g_weight = np.ones(rows + m)
        k = 0
        for i in range(nv):
            if guarded[i] == 1.0:
                g_psi[k, i] = 1.0
                g_rate[k] = min(max(qd[i], low[i]), high[i])
                k += 1
        g_psi[rows:] = psi
        g_rate[rows:] = rate
        g_weight[rows:] = weight
        g_start = np.empty(level_start.shape[0] + 1, dtype=np.int64)
        g_start[0] = 0
        g_start[1:] = level_start + rows
        tasks_qd, null_posture, g_s_min, g_damp = solve_levels(
            g_psi, g_rate, g_weight, g_start, posture, use_posture, damping, eps, rank_tol
        )
        qd = tasks_qd + null_posture
        s_min = g_s_min[1:]
        damp = g_damp[1:]
    level_res = residuals(psi, rate, qd, level_start)
    task_res = residuals(psi, rate, qd, task_start)
    # the posture, lowest of all, yields first: shrink it until the joint velocity limits hold
    alpha = 1.0
    for i in range(nv):
        n = null_posture[i]
        if n != 0.0:
            lim = velocity_limits[i]
            room = (lim - tasks_qd[i]) / n if n > 0.0 else (-lim - tasks_qd[i]) / n
            alpha = min(alpha, max(room, 0.0))
    qd = tasks_qd + alpha * null_posture
    speed_scale = 1.0
    v = tool_linear_jacobian @ qd
    speed = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    if speed > max_tool_speed:
        speed_scale = max_tool_speed / speed
        qd = qd * speed_scale
    ratio = 0.0
    for i in range(nv):
        ratio = max(ratio, abs(qd[i]) / velocity_limits[i])
    joint_scale = 1.0
    if ratio > 1.0:
        joint_scale = 1.0 / ratio
        qd = qd * joint_scale
    n_guarded = int(guarded.sum())
    return qd, level_res, task_res, s_min, damp, speed_scale, joint_scale, guarded, n_guarded
