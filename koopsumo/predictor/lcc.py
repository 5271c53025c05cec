"""Linearised mixed-platoon model of leading cruise control (LCC), for ``lti_mpc``.

The per-vehicle linearisation (alpha1..alpha3) is :func:`koopsumo.idm.linearization`.

Follows docs/DESIGN.md §8 (Wang et al.'s LCC model, as in soc-ucsd/DeeP-LCC's
``traffic_linear_model``), with koopsumo's gap convention: the spacing ``s`` is the
bumper-to-bumper gap [m], which is the ``s`` of the IDM formula SUMO simulates
(SUMO's ``getLeader`` gap + minGap, docs/DESIGN.md).

HDV law ``a = F(s, sdot, v)`` with ``sdot = v_leader - v``; linearised at
``(s*, 0, v*)``::

    alpha1 = dF/ds,   alpha2 = dF/dsdot - dF/dv,   alpha3 = dF/dsdot

Errors ``s~ = s - s*``, ``v~ = v - v*``; state ``x = [s~_1, v~_1, ..., s~_n, v~_n]``;
CAV input ``u`` = acceleration [m/s^2]; external input ``eps = v_0 - v*`` (head)::

    HDV:  ds~_i/dt = v~_{i-1} - v~_i,   dv~_i/dt = alpha1 s~_i - alpha2 v~_i + alpha3 v~_{i-1}
    CAV:  ds~_i/dt = v~_{i-1} - v~_i,   dv~_i/dt = u_i

Unlike the reference, vehicle 1 gets the CAV block when it is a CAV, and the head's
error enters vehicle 1's rows (1 in s~_1, alpha3 in v~_1 for an HDV).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np


def lcc_continuous(
    is_cav: Sequence[bool] | np.ndarray, alphas: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Continuous-time LCC matrices ``dx/dt = A x + B u + H eps``.

    Args:
        is_cav: (n,) vehicles 1..n behind the head.
        alphas: (n, 3) per-vehicle (alpha1, alpha2, alpha3); rows of CAVs are ignored.
    Returns:
        A (2n, 2n), B (2n, m) with m CAVs in platoon order, H (2n, 1).
    """
    cav = np.asarray(is_cav, bool)
    n, m = len(cav), int(cav.sum())
    A = np.zeros((2 * n, 2 * n))
    B = np.zeros((2 * n, m))
    H = np.zeros((2 * n, 1))
    j = 0
    for i in range(n):
        r = 2 * i
        a1, a2, a3 = (0.0, 0.0, 0.0) if cav[i] else tuple(alphas[i])
        A[r, r + 1] = -1.0
        A[r + 1, r], A[r + 1, r + 1] = a1, -a2
        if i == 0:
            H[r, 0], H[r + 1, 0] = 1.0, a3
        else:
            A[r, r - 1] = 1.0
            A[r + 1, r - 1] = a3
        if cav[i]:
            B[r + 1, j] = 1.0
            j += 1
    return A, B, H


def euler(A: np.ndarray, B: np.ndarray, H: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Forward Euler: ``A_d = I + dt A``, ``B_d = dt B``, ``H_d = dt H``."""
    return np.eye(A.shape[0]) + dt * A, dt * B, dt * H


def output_matrix(is_cav: Sequence[bool] | np.ndarray) -> np.ndarray:
    """C (n + m, 2n): ``y = [v~_1 .. v~_n, s~ of each CAV]`` (reference measure_type 3)."""
    cav = np.asarray(is_cav, bool)
    n = len(cav)
    idx = np.flatnonzero(cav)
    C = np.zeros((n + len(idx), 2 * n))
    C[np.arange(n), 2 * np.arange(n) + 1] = 1.0
    C[n + np.arange(len(idx)), 2 * idx] = 1.0
    return C


def lifted(Ad: np.ndarray, Bd: np.ndarray, C: np.ndarray, steps: int) -> tuple[np.ndarray, np.ndarray]:
    """Observability and Toeplitz matrices over ``steps`` samples.

    ``Y = O x(0) + T W`` with ``Y = [y(0); ..; y(steps-1)]``, ``W = [w(0); ..]`` the
    inputs with matrix Bd (w(k) acts on x(k+1)).

    Returns:
        O (steps p, nx), T (steps p, steps nw) block lower triangular (zero diagonal).
    """
    p, nx = C.shape
    nw = Bd.shape[1]
    O = np.empty((steps * p, nx))
    marks = []  # C A^k B
    CA = C.copy()
    for k in range(steps):
        O[k * p : (k + 1) * p] = CA
        marks.append(CA @ Bd)
        CA = CA @ Ad
    T = np.zeros((steps * p, steps * nw))
    for k in range(1, steps):
        for j in range(k):
            T[k * p : (k + 1) * p, j * nw : (j + 1) * nw] = marks[k - 1 - j]
    return O, T


#: the IDM parameters :func:`linearize` takes, in its column order
IDM_KEYS = ("a", "b", "s0", "T", "v0", "delta")


def linearize(prm: np.ndarray, v_star: np.ndarray) -> np.ndarray:
    """:func:`koopsumo.idm.linearization` for many vehicles at once.

    Args:
        prm: (n, 6) IDM parameters in :data:`IDM_KEYS` order. v_star: (n,) speeds [m/s],
            below each v0.
    Returns:
        (n, 4): s* [m], alpha1 [1/s^2], alpha2, alpha3 [1/s].
    """
    a, b, s0, T, v0, delta = prm.T
    v = np.maximum(np.asarray(v_star, float), 0.0)
    r = 1.0 - (v / v0) ** delta
    if np.any(r <= 0):
        raise ValueError(f"v_star {v[r <= 0][0]} has no IDM equilibrium (v0 = {v0[r <= 0][0]})")
    sd = s0 + T * v
    s = sd / np.sqrt(r)
    alpha1 = 2.0 * a * sd**2 / s**3
    alpha3 = np.sqrt(a / b) * v * sd / s**2
    free = np.where(v > 0, a * delta * np.where(v > 0, v, 1.0) ** (delta - 1.0) / v0**delta, 0.0)
    alpha2 = alpha3 + free + 2.0 * a * T * sd / s**2
    return np.stack([s, alpha1, alpha2, alpha3], axis=1)
