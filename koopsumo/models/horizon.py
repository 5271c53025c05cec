"""Predictions past a model's own horizon, and the horizons the evaluator reports.

Every Koopman model and the LSTM encoder-decoder run any number of steps by
themselves (``s(t+1) = A s(t) + B v_l(t)``; the decoder LSTM takes one leader speed per
step), as the MPC uses them. The MLP baseline outputs exactly its F steps; further ahead
it is chained: the F predicted steps become the newest rows of the next history
window, ``x = [v, h, v_l - v, a, l]`` with the measured leader speed, ``a`` the backward
difference of the predicted speed and the last length, and the last predicted step is
the next block's ``es(T)``. The first block is the model's own prediction, unchanged.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import torch

from koopsumo import DT, F_HORIZON
from koopsumo.data.windows import ES_INDEX, Normalizer, Windows
from koopsumo.errors import DataError

#: default horizons of the evaluator [s] (the controller's is added by the CLI)
DEFAULT_HORIZONS: tuple[float, ...] = (0.6, 1.2, 1.8, 3.6, 6.0)
#: longest horizon the evaluator accepts [s]
MAX_HORIZON_S = 60.0


def horizon_steps(horizons: tuple[float, ...] | list[float], dt: float = DT) -> tuple[int, ...]:
    """Sorted, distinct prediction steps of horizons in seconds; one-line DataError for a
    horizon <= 0, above :data:`MAX_HORIZON_S` or not a whole number of steps of ``dt``."""
    out = set()
    for h in horizons:
        k = round(h / dt) if math.isfinite(h) else 0
        if not math.isfinite(h) or h <= 0 or h > MAX_HORIZON_S:
            raise DataError(f"--horizons {h:g}; allowed: seconds in (0, {MAX_HORIZON_S:g}]")
        if abs(k * dt - h) > 1e-6 * max(1.0, h):
            raise DataError(f"--horizons {h:g}; allowed: whole steps of {dt:g} s (e.g. {max(k, 1) * dt:.2f})")
        out.add(int(k))
    if not out:
        raise DataError("--horizons: none given; allowed: one or more seconds, e.g. 0.6 1.8 6.0")
    return tuple(sorted(out))


def check_reach(w: Windows, steps: tuple[int, ...], dt: float = DT) -> dict[int, int]:
    """Windows that reach each step (their event is measured there); DataError when none does."""
    nf = np.full(len(w), w.F) if w.n_future is None else w.n_future
    reach = {k: int(np.sum(nf >= k)) for k in steps}
    longest = int(nf.max()) if len(nf) else 0
    for k, n in reach.items():
        if n == 0:
            raise DataError(
                f"--horizons {k * dt:g}: longer than every evaluation window's future (the longest "
                f"reaches {longest * dt:g} s); allowed: horizons up to {longest * dt:g} s for these data"
            )
    return reach


def eval_horizon(steps: tuple[int, ...]) -> int:
    """Future steps the evaluation windows need: the longest horizon, at least the networks' F."""
    return max(F_HORIZON, *steps)


def predict_chained(
    model: Any, norm: Normalizer, w: Windows, F: int, batch_size: int = 1024, device: str = "cpu"
) -> np.ndarray:
    """es predictions (n, w.F, 3) [h m, v m/s, dv m/s] of a model whose output is F steps,
    chained in blocks of F (module docstring). Leader speeds past ``w.F`` repeat the last."""
    P, n = w.P, len(w)
    blocks = -(-w.F // F)
    vl = w.v_leader()  # float32, as to_tensors
    vl = np.concatenate([vl, np.repeat(w.seq[:, -1:, 0] + w.seq[:, -1:, 2], blocks * F + 1 - w.F, axis=1)], axis=1)
    hist = w.seq[:, :P]
    es0 = w.seq[:, P - 1][:, list(ES_INDEX)]
    out = []
    for j in range(blocks):
        xn = torch.from_numpy(((hist - norm.x_mean) / norm.x_std).astype(np.float32))
        e0 = torch.from_numpy((es0 / norm.es_scale).astype(np.float32))
        vb = torch.from_numpy((vl[:, j * F : (j + 1) * F] / norm.vl_scale).astype(np.float32))
        parts = []
        with torch.inference_mode():
            for i in range(0, n, batch_size):
                sl = slice(i, i + batch_size)
                parts.append(model.predict(xn[sl].to(device), e0[sl].to(device), vb[sl].to(device)).cpu().numpy())
        pred = (np.concatenate(parts) if parts else np.zeros((0, F, 3), np.float32)).astype(np.float64)
        pred = pred * norm.es_scale
        out.append(pred)
        h, v = pred[:, :, 0], pred[:, :, 1]
        v_prev = np.concatenate([hist[:, -1:, 0], v[:, :-1]], axis=1)
        v_l = vl[:, j * F + 1 : (j + 1) * F + 1]
        length = np.repeat(hist[:, -1:, 4], F, axis=1)
        rows = np.stack([v, h, v_l - v, (v - v_prev) / DT, length], axis=-1)
        hist = np.concatenate([hist, rows], axis=1)[:, -P:]
        es0 = rows[:, -1][:, list(ES_INDEX)]
    return np.concatenate(out, axis=1)[:, : w.F] if out else np.zeros((0, w.F, 3))
