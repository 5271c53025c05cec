"""Batched prediction in physical units and the paper's Table 2 metrics."""

from __future__ import annotations

import numpy as np
import torch

from koopsumo import DT, F_HORIZON
from koopsumo.data.windows import ES_INDEX, Normalizer, Windows, future_mask
from koopsumo.models.koopnet import TorchPredictor

#: Table 2 columns: prediction steps of 0.6, 1.2, 1.8 s at dt = 0.12 s
TABLE_STEPS: tuple[int, ...] = (5, 10, 15)


def horizon_label(step: int, dt: float = DT) -> str:
    """Column label of a prediction step: ``1.2s``, ``6.0s``, ``0.36s`` (two decimals where needed)."""
    t = f"{step * dt:.2f}"
    return (t[:-1] if t.endswith("0") else t) + "s"


def to_tensors(w: Windows, norm: Normalizer) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    """Network tensors of windows.

    Returns:
        xw (n, P+F, 5) mean/std-normalised; es_t (n, F+1, 3) es / es_scale;
        vl (n, F) v_leader / vl_scale. All float32.
    """
    xw = ((w.seq - norm.x_mean) / norm.x_std).astype(np.float32)
    es_t = (w.es() / norm.es_scale).astype(np.float32)
    vl = (w.v_leader() / norm.vl_scale).astype(np.float32)
    return torch.from_numpy(xw), torch.from_numpy(es_t), torch.from_numpy(vl)


def predict_physical(
    model: TorchPredictor,
    norm: Normalizer,
    w: Windows,
    batch_size: int = 1024,
    scenario_probs: np.ndarray | None = None,
    device: str = "cpu",
) -> np.ndarray:
    """es predictions (n, F, 3) = [h m, v m/s, dv m/s] at T+1..T+F for every window."""
    model.eval()
    P = w.P
    fixed_f = getattr(model, "fixed_horizon", None)
    if fixed_f is not None and w.F > fixed_f:  # a direct multi-step model: chained blocks of its horizon
        from koopsumo.models.horizon import predict_chained

        return predict_chained(model, norm, w, fixed_f, batch_size, device)
    xw, es_t, vl = to_tensors(w, norm)
    sp = None if scenario_probs is None else torch.as_tensor(scenario_probs, dtype=torch.float32, device=device)
    out = []
    with torch.inference_mode():
        for i in range(0, len(w), batch_size):
            sl = slice(i, i + batch_size)
            pred = model.predict(xw[sl, :P].to(device), es_t[sl, 0].to(device), vl[sl].to(device), sp)
            out.append(pred.cpu().numpy())
    if not out:
        return np.zeros((0, w.F, 3))
    return np.concatenate(out).astype(np.float64) * norm.es_scale


def rmse_per_step(pred: np.ndarray, true: np.ndarray) -> dict[str, np.ndarray]:
    """RMSE over windows per step for v (m/s) and h (m); pred/true (n, F, 3) [h, v, dv].

    A step counts only the windows where ``true`` is measured (finite, :func:`true_future`);
    a non-finite prediction where it is measured stays in (NaN); no window: NaN.
    """
    err = pred - true
    measured = np.isfinite(true[:, :, :2])
    if measured.all():
        return {"v": np.sqrt(np.mean(err[:, :, 1] ** 2, axis=0)), "h": np.sqrt(np.mean(err[:, :, 0] ** 2, axis=0))}
    se = np.where(measured, err[:, :, :2], 0.0) ** 2
    n = measured.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mse = np.where(n > 0, se.sum(axis=0) / n, np.nan)
    return {"v": np.sqrt(mse[:, 1]), "h": np.sqrt(mse[:, 0])}


def table_row(
    pred: np.ndarray, true: np.ndarray, steps: tuple[int, ...] = TABLE_STEPS, avg_steps: int = F_HORIZON
) -> dict[str, float]:
    """Paper Table 2 row: v/h RMSE at each of ``steps`` (default 0.6, 1.2, 1.8 s) and the
    average over the first ``avg_steps`` steps (the networks' horizon F = 15, 1.8 s).

    The average is the RMSE over those steps pooled (sqrt of the mean squared error).
    """
    r = rmse_per_step(pred, true)
    row: dict[str, float] = {}
    for q in ("v", "h"):
        for k in steps:
            if k <= len(r[q]):
                row[f"{q}_{horizon_label(k)}"] = float(r[q][k - 1])
        row[f"{q}_avg"] = float(np.sqrt(np.mean(r[q][:avg_steps] ** 2)))
    return row


def true_future(w: Windows) -> np.ndarray:
    """(n, F, 3) true es at T+1..T+F [h, v, dv]; NaN at steps past the end of a window's
    event (windows of :func:`koopsumo.data.windows.extend_future`)."""
    out = w.seq[:, w.P :][:, :, list(ES_INDEX)].astype(np.float64)
    if w.n_future is not None:
        out[~future_mask(w)] = np.nan
    return out
