"""Figures of paper Section 5: RMSE per step (5a), predicted vs true (5b),
scenario clusters (6) and scenario override (8). Matplotlib, Agg backend, PNG."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import torch

from koopsumo.data.windows import Normalizer, Windows
from koopsumo.models.koopnet import KoopmanNet
from koopsumo.models.metrics import predict_physical, true_future


def plot_rmse_per_step(
    per_step: pd.DataFrame, path: Path, marks: list[float] | None = None, controller_horizon: float | None = None
) -> None:
    """Fig. 5a over every evaluated step; thin lines at the table's horizons ``marks`` [s],
    a dashed one at the controller's horizon [s]."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    t = per_step.index.to_numpy() * 0.12
    for col in per_step.columns:
        name, q = col.rsplit(":", 1)
        ax = axes[0] if q == "v" else axes[1]
        lw, c = (2.5, "red") if name.startswith("AdapKoopnet") else (1.2, None)
        ax.plot(
            t,
            per_step[col],
            label=name,
            lw=lw,
            color=c,
            ls="--" if name in ("Constant speed", "IDM (calibrated)") else "-",
        )
    for ax in axes:
        for t_mark in marks or []:
            ax.axvline(t_mark, color="0.85", lw=0.8, zorder=0)
        if controller_horizon is not None:
            ax.axvline(controller_horizon, color="k", lw=1, ls=":", label="controller horizon")
    axes[0].set(xlabel="prediction time [s]", ylabel="velocity RMSE [m/s]")
    axes[1].set(xlabel="prediction time [s]", ylabel="gap RMSE [m]")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def plot_pred_vs_true(pred: np.ndarray, true: np.ndarray, path: Path, name: str, step: int) -> None:
    fig, axes = plt.subplots(1, 2, figsize=(10, 4.5))
    for ax, j, lab in ((axes[0], 0, "gap [m]"), (axes[1], 1, "velocity [m/s]")):
        x, y = true[:, step - 1, j], pred[:, step - 1, j]
        keep = np.isfinite(x) & np.isfinite(y)  # windows measured that far ahead
        x, y = x[keep], y[keep]
        if not len(x):
            continue
        hb = ax.hexbin(x, y, gridsize=60, bins="log", cmap="viridis", mincnt=1)
        lo, hi = float(min(x.min(), y.min())), float(max(x.max(), y.max()))
        ax.plot([lo, hi], [lo, hi], "r--", lw=1)
        ax.set(xlabel=f"true {lab}", ylabel=f"predicted {lab}", title=f"{name}, {step * 0.12:.1f} s")
        fig.colorbar(hb, ax=ax, label="log10 count")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def scenario_probs(model: KoopmanNet, norm: Normalizer, w: Windows, batch: int = 1024) -> np.ndarray:
    """(n, K) DSR scenario probabilities of each window's history."""
    xw = torch.from_numpy(((w.history() - norm.x_mean) / norm.x_std).astype(np.float32))
    out = []
    model.eval()
    with torch.inference_mode():
        for i in range(0, len(w), batch):
            probs = model.encode(xw[i : i + batch, : w.P])[1]
            assert probs is not None, "scenario probabilities need an adaptive (DSR) model"
            out.append(probs.numpy())
    return np.concatenate(out)


def plot_scenarios(
    model: KoopmanNet, norm: Normalizer, w: Windows, path: Path, name: str, probs: np.ndarray | None = None
) -> None:
    """Fig. 6; ``probs``: the windows' scenario probabilities when already computed."""
    p = scenario_probs(model, norm, w) if probs is None else probs
    k = p.argmax(axis=1)
    K = p.shape[1]
    hist = w.history()
    h_mean, v_mean, dv_mean = hist[:, :, 1].mean(1), hist[:, :, 0].mean(1), hist[:, :, 2].mean(1)
    fig, axes = plt.subplots(2, K, figsize=(4 * K, 7.5))
    for j in range(K):
        sel = k == j
        ax = axes[0, j]
        if sel.any():
            ax.hist2d(h_mean[sel], v_mean[sel], bins=40, cmap="jet", density=True, cmin=1e-9)
        ax.set(title=f"scenario {j + 1}: {sel.mean():.0%} of windows", xlabel="mean gap [m]", ylabel="mean speed [m/s]")
        ax = axes[1, j]
        if sel.any():
            sc = ax.scatter(dv_mean[sel], h_mean[sel], c=v_mean[sel], s=3, cmap="viridis")
            fig.colorbar(sc, ax=ax, label="mean speed [m/s]")
        ax.set(xlabel="mean dv [m/s]", ylabel="mean gap [m]")
    fig.suptitle(f"{name}: DSR scenario clusters (argmax of scenario probabilities)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_override(
    model: KoopmanNet, norm: Normalizer, w: Windows, path: Path, name: str, probs: np.ndarray | None = None
) -> None:
    """Fig. 8: predictions of two windows with adaptive and forced scenario probabilities."""
    p = scenario_probs(model, norm, w) if probs is None else probs
    K = p.shape[1]
    picks = [int(np.argmax(p.max(axis=1))), int(np.argmin(p.max(axis=1)))]  # most / least certain
    sub = w.subset(np.array(picks))
    true = true_future(sub)
    adaptive = predict_physical(model, norm, sub)
    forced = [predict_physical(model, norm, sub, scenario_probs=np.eye(K)[j]) for j in range(K)]
    t = np.arange(1, w.F + 1) * 0.12
    fig, axes = plt.subplots(2, 2, figsize=(11, 7))
    for r, i in enumerate(range(len(picks))):
        for c, (j, lab) in enumerate(((0, "gap [m]"), (1, "velocity [m/s]"))):
            ax = axes[r, c]
            ax.plot(t, true[i, :, j], "k-", lw=2, label="observed")
            ax.plot(t, adaptive[i, :, j], "r--", lw=2, label="adaptive")
            for k in range(K):
                ax.plot(t, forced[k][i, :, j], lw=1, label=f"forced scenario {k + 1}")
            p_text = ":".join(f"{x:.3f}" for x in p[picks[i]])
            ax.set(xlabel="prediction time [s]", ylabel=lab, title=f"window {picks[i]}, p = {p_text}")
            if r == 0 and c == 0:
                ax.legend(fontsize=7)
    fig.suptitle(f"{name}: manual scenario override")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
