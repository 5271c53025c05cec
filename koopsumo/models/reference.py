"""Reference predictors that need no network: constant speed and a calibrated IDM.

Both get the same inputs as the Koopman models: the follower's state at T and the
leader's speeds over the horizon (which the gap update uses). The gap is integrated
with the trapezoidal rule: h(t+1) = h(t) + dt ((vl(t) + vl(t+1)) - (v(t) + v(t+1))) / 2.
"""

from __future__ import annotations

import hashlib

import numpy as np
from scipy.optimize import least_squares

from koopsumo import DT
from koopsumo.data.windows import Windows

IDM_NAMES = ("a", "b", "s0", "T", "v0")
IDM_X0 = np.array([1.13, 4.0, 8.16, 1.13, 35.96])  # docs/DESIGN.md car values as the start
IDM_LO = np.array([0.1, 0.3, 0.0, 0.1, 5.0])
IDM_HI = np.array([5.0, 10.0, 15.0, 4.0, 60.0])


def _leader(w: Windows) -> np.ndarray:
    """(n, F + 1) leader speeds v_leader(T + f), f = 0..F [m/s]."""
    s = w.seq[:, w.P - 1 :].astype(np.float64)
    return s[:, :, 0] + s[:, :, 2]


def constant_speed(w: Windows, dt: float = DT) -> np.ndarray:
    """es predictions (n, F, 3) [h, v, dv] with the follower holding v(T)."""
    s0 = w.seq[:, w.P - 1].astype(np.float64)
    vl = _leader(w)
    v = np.repeat(s0[:, 0:1], w.F + 1, axis=1)
    h = s0[:, 1:2] + np.cumsum(dt * ((vl[:, :-1] + vl[:, 1:]) - (v[:, :-1] + v[:, 1:])) / 2, axis=1)
    return np.stack([h, v[:, 1:], vl[:, 1:] - v[:, 1:]], axis=-1)


def idm_rollout(params: np.ndarray, w: Windows, dt: float = DT, delta: float = 4.0) -> np.ndarray:
    """es predictions (n, F, 3) of an IDM with params (a, b, s0, T, v0) [SI units]."""
    a, b, s0, T, v0 = params
    st = w.seq[:, w.P - 1].astype(np.float64)
    vl = _leader(w)
    v, h = st[:, 0].copy(), st[:, 1].copy()
    out = np.empty((len(w), w.F, 3))
    for f in range(w.F):
        dv_closing = v - vl[:, f]
        s_star = s0 + np.maximum(0.0, v * T + v * dv_closing / (2.0 * np.sqrt(a * b)))
        acc = a * (1.0 - (v / v0) ** delta - (s_star / np.maximum(h, 0.1)) ** 2)
        v_new = np.maximum(v + dt * acc, 0.0)
        h = h + dt * ((vl[:, f] + vl[:, f + 1]) - (v + v_new)) / 2.0
        v = v_new
        out[:, f] = np.stack([h, v, vl[:, f + 1] - v], axis=1)
    return out


def calibrate_idm(w: Windows, max_windows: int = 4000, seed: int = 0, dt: float = DT) -> tuple[np.ndarray, dict]:
    """Least-squares IDM on the 15-step rollout of (a subset of) training windows.

    Residuals: speed and gap errors over all horizon steps, each divided by its
    standard deviation in the data so that both count. Returns (params, report).
    """
    if len(w) > max_windows:
        w = w.subset(np.sort(np.random.default_rng(seed).choice(len(w), max_windows, replace=False)))
    true = w.seq[:, w.P :].astype(np.float64)
    sv, sh = max(true[:, :, 0].std(), 0.1), max(true[:, :, 1].std(), 0.1)

    def resid(p: np.ndarray) -> np.ndarray:
        pred = idm_rollout(p, w, dt)
        return np.concatenate(
            [((pred[:, :, 1] - true[:, :, 0]) / sv).ravel(), ((pred[:, :, 0] - true[:, :, 1]) / sh).ravel()]
        )

    res = least_squares(resid, IDM_X0, bounds=(IDM_LO, IDM_HI), x_scale=IDM_X0, max_nfev=200)
    return res.x, {
        "params": dict(zip(IDM_NAMES, map(float, res.x), strict=False)),
        "windows": len(w),
        "cost": float(res.cost),
        "success": bool(res.success),
        "delta": 4.0,
    }


#: calibrations done in this process, keyed by the windows' content and the settings
_IDM_CACHE: dict[tuple, tuple[np.ndarray, dict]] = {}


def calibrate_idm_cached(w: Windows, max_windows: int = 4000, seed: int = 0, dt: float = DT) -> tuple[np.ndarray, dict]:
    """:func:`calibrate_idm`, computed once per process for the same windows and settings.

    The key is a SHA-256 of the windows' data (steps, P, F) with ``max_windows``, ``seed``
    and ``dt``, so a changed data set or setting never reuses a fit. In memory only: one
    calibration costs seconds (docs/PERFORMANCE.md), too little for a file cache.
    """
    digest = hashlib.sha256(np.ascontiguousarray(w.seq).tobytes()).hexdigest()
    key = (digest, w.seq.shape, w.P, w.F, int(max_windows), int(seed), float(dt))
    if key not in _IDM_CACHE:
        _IDM_CACHE[key] = calibrate_idm(w, max_windows=max_windows, seed=seed, dt=dt)
    params, report = _IDM_CACHE[key]
    return params.copy(), dict(report)
