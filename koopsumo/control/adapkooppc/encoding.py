"""AdapKoopPC's per-step encoding of the HDVs and its plan diagnostics (numpy only)."""

from __future__ import annotations

from typing import Any

import numpy as np

from koopsumo.errors import DataError
from koopsumo.observation import Observation


def encode_chain(
    model: Any,
    obs: Observation,
    hdv_pos: np.ndarray,
    A: np.ndarray,
    B: np.ndarray,
    P: int,
    every: int,
    step: int,
    s_prev: np.ndarray | None,
    vl_prev: np.ndarray,
) -> tuple[np.ndarray, np.ndarray | None, np.ndarray]:
    """Koopman states (nh, d) of the chain's HDVs, one batched encoder call.

    With ``every = k > 1`` only every k-th HDV (round robin) is encoded from its
    history; the others advance their previous state with the model's own linear
    evolution ``s <- A s + B v_l`` driven by the leader speed measured at the previous
    step (an approximation the paper does not make; default k = 1). Returns the states
    and the (previous state, leader speed) pair for the next step.
    """
    n_h, d = len(hdv_pos), A.shape[0]
    if n_h == 0:
        return np.zeros((0, d)), s_prev, vl_prev
    if every == 1 or s_prev is None:
        fresh = np.arange(n_h)
    else:
        fresh = np.flatnonzero((np.arange(n_h) + step) % every == 0)
    if every > 1 and s_prev is not None:
        s = s_prev @ A.T + np.outer(vl_prev, B[:, 0])
    else:
        s = np.empty((n_h, d))
    if len(fresh):
        pos = hdv_pos[fresh]
        enc = np.asarray(model.encode(obs.history[pos, -P:, :]), np.float64)
        if enc.shape != (len(fresh), d):
            raise DataError(f"model encode: returned shape {enc.shape}; expected ({len(fresh)}, {d})")
        s[fresh] = enc
    if every > 1:
        return s, s, obs.speed[hdv_pos - 1].copy()
    return s, s_prev, vl_prev


def planned_states(
    systems: list[Any], last_free: np.ndarray | None, last_ids: list[str], N: int
) -> dict[str, np.ndarray]:
    """Planned prediction per vehicle id of the last step: (N, 3) rows [h, v, a] (CAV)
    or [h, v, dv] (HDV), for systems whose last solve succeeded."""
    out: dict[str, np.ndarray] = {}
    if last_free is None:
        return out
    for sysm in systems:
        if sysm.prev_x is None or sysm.age != 1:
            continue
        pred = sysm.problem.pred
        es = (last_free[sysm.rows] + pred.gamma @ sysm.prev_x[: sysm.problem.nu]).reshape(N, pred.n, 3)
        for j, i in enumerate(sysm.members):
            out[last_ids[i]] = es[:, j]
    return out
