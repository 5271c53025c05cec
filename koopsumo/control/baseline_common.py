"""Pieces shared by the control baselines (``basic_mpc``, ``lti_mpc``, ``deep_lcc``).

Past-window convention (soc-ucsd/DeeP-LCC, ``baselines.md``): at control step k the
controller has the samples j = k-Tini .. k-1 and plans u(k) .. u(k+N-1); the outputs
it weights are y(k) .. y(k+N-1). ``u(j)`` is the CAV acceleration realised over
(j, j+1] [m/s^2], which SUMO reports at j+1 (``Observation.history[..., 3]``); it is the
commanded one unless the safety filter changed it.
"""
from __future__ import annotations

import math
from typing import Any, Mapping

import numpy as np

from koopsumo.observation import Observation
from koopsumo.errors import ConfigError


def parse_params(name: str, params: Mapping[str, Any] | None, defaults: Mapping[str, Any],
                 positive: tuple[str, ...] = (), integer: tuple[str, ...] = ()) -> dict[str, Any]:
    """Defaults overridden by ``params``; unknown keys and bad values raise ConfigError.

    Args:
        name: controller name (for messages). defaults: key -> default value; its type
            (bool / int / float / str) is the allowed type.
        positive: keys that must be > 0. integer: keys that must be integers.
    """
    params = dict(params or {})
    unknown = sorted(set(params) - set(defaults))
    if unknown:
        raise ConfigError(f"controller.params.{unknown[0]}: unknown key for {name!r}; "
                          f"allowed: {', '.join(sorted(defaults))}")
    out = dict(defaults)
    for key, val in params.items():
        ref = defaults[key]
        ok = True
        if isinstance(ref, bool):
            ok = isinstance(val, bool)
        elif key in integer or isinstance(ref, int):
            ok = isinstance(val, int) and not isinstance(val, bool)
        elif isinstance(ref, float):
            ok = isinstance(val, (int, float)) and not isinstance(val, bool) and math.isfinite(val)
            val = float(val) if ok else val
        elif isinstance(ref, str):
            ok = isinstance(val, str)
        if not ok:
            raise ConfigError(f"controller.params.{key}: {val!r} is not allowed for {name!r}; "
                              f"allowed: a {type(ref).__name__}")
        out[key] = val
    for key in positive:
        if not out[key] > 0:
            raise ConfigError(f"controller.params.{key}: {out[key]!r} is not allowed for {name!r}; "
                              "allowed: > 0")
    return out


def check_bounds(name: str, lo_key: str, hi_key: str, p: Mapping[str, Any]) -> None:
    if not p[lo_key] < p[hi_key]:
        raise ConfigError(f"controller.params.{lo_key}: {p[lo_key]!r} is not allowed for {name!r}; "
                          f"allowed: < {hi_key} ({p[hi_key]!r})")


def past_window(obs: Observation, t_ini: int) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Samples j = k-Tini .. k-1 from the observation's history.

    Returns:
        v (n+1, Tini) speeds at j [m/s] (head first), h (n+1, Tini) gaps at j [m],
        a_next (n+1, Tini) accelerations realised over (j, j+1] [m/s^2],
        v_next (n+1, Tini) speeds at j+1 [m/s].
    """
    H = obs.history
    if H.shape[1] < t_ini + 1:
        raise ConfigError(f"controller.params.t_ini: {t_ini} needs {t_ini + 1} history steps, "
                          f"the observation keeps {H.shape[1]}; allowed: <= {H.shape[1] - 1}")
    past = H[:, -t_ini - 1:-1]
    nxt = H[:, -t_ini:]
    return past[:, :, 0], past[:, :, 1], nxt[:, :, 3], nxt[:, :, 0]


def shifted(plan: np.ndarray | None, steps: int, width: int) -> np.ndarray:
    """Previous plan (steps, width) shifted one step, last row repeated (zeros if none)."""
    if plan is None:
        return np.zeros((steps, width))
    return np.vstack([plan[1:], plan[-1:]])


def timings(encode: float, assemble: float, solve: float, total: float) -> dict[str, float]:
    """Per-step timing dict [ms] in the Controller protocol's names."""
    return {"encode_ms": encode, "assemble_ms": assemble, "solve_ms": solve, "total_ms": total}
