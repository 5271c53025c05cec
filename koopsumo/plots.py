"""Plots of one run: time-space diagram (paper Fig. 11) and per-vehicle evolution
(Figs. 9-10). Matplotlib with the non-interactive Agg backend."""

from __future__ import annotations

from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from matplotlib.collections import LineCollection

#: colour map of speed in time-space diagrams: red = slow (stopped), green = free flow
SPEED_CMAP = "RdYlGn"


def draw_time_space(
    ax: plt.Axes,
    t: np.ndarray,
    x: np.ndarray,
    v: np.ndarray,
    ids: np.ndarray,
    vmin: float = 0.0,
    vmax: float | None = None,
    lw: float = 1.0,
) -> LineCollection:
    """Speed-coloured trajectories (x = time [s], y = position [m], colour = speed [m/s]).

    One line per vehicle, cut where the vehicle jumps (a step longer than 1.5 s or a
    position that goes back: another lane or edge); returns the collection for a colour bar.
    """
    t, x, v, ids = (np.asarray(a) for a in (t, x, v, ids))
    order = np.lexsort((t, ids))
    t, x, v, ids = t[order], x[order], v[order], ids[order]
    same = (ids[1:] == ids[:-1]) & (np.diff(t) < 1.5) & (np.diff(x) >= -1.0)
    segs = np.stack([np.stack([t[:-1], x[:-1]], 1), np.stack([t[1:], x[1:]], 1)], 1)[same]
    lc = LineCollection(segs, cmap=SPEED_CMAP, linewidths=lw)
    lc.set_array(v[:-1][same])
    lc.set_clim(vmin, vmax if vmax is not None else max(vmin + 1.0, float(np.nanmax(v)) if len(v) else 1.0))
    ax.add_collection(lc)
    if len(segs):
        ax.set_xlim(float(t.min()), float(t.max()))
        ax.set_ylim(float(np.nanmin(x)), float(np.nanmax(x)))
    ax.set_xlabel("time [s]")
    ax.set_ylabel("position [m]")
    return lc


def time_space(traj: pd.DataFrame, path: Path, title: str = "") -> None:
    """Time-space diagram of a run on the generated road, coloured by speed (paper Fig. 11)."""
    fig, ax = plt.subplots(figsize=(9, 5.5))
    v = traj["speed"].to_numpy(float)
    lo = float(np.floor(np.nanmin(v))) if len(v) else 0.0
    lc = draw_time_space(ax, traj["t"], traj["pos"], v, traj["id"], vmin=max(0.0, lo), lw=1.2)
    fig.colorbar(lc, ax=ax, label="speed [m/s]")
    ax.set_title(title or "time-space diagram")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def evolution(traj: pd.DataFrame, path: Path, title: str = "") -> None:
    """Speed, gap and acceleration per vehicle over time; head dashed, CAVs thick."""
    fig, axes = plt.subplots(3, 1, figsize=(10, 9), sharex=True)
    cav_colors = iter(plt.cm.tab10(np.arange(10)))
    hdv_cmap = plt.cm.Greys
    ids = list(dict.fromkeys(traj["id"]))
    for k, (vid, g) in enumerate(traj.groupby("id", sort=False)):
        role = g["role"].iloc[0]
        if role == "head":
            kw = dict(color="gold", ls="--", lw=2.0, label="head")
        elif role == "cav":
            kw = dict(color=next(cav_colors, "blue"), lw=2.4, label=vid)
        else:
            shade = 0.35 + 0.5 * k / max(1, len(ids))
            kw = dict(color=hdv_cmap(shade), lw=0.9, label=vid if len(ids) <= 12 else None)
            if g["type"].iloc[0] == "truck":
                kw["ls"] = ":"
        axes[0].plot(g["t"], g["speed"], **kw)
        if role != "head":
            axes[1].plot(g["t"], g["gap"], **{k2: v for k2, v in kw.items() if k2 != "label"})
        axes[2].plot(g["t"], g["accel"], **{k2: v for k2, v in kw.items() if k2 != "label"})
    axes[0].set_ylabel("speed [m/s]")
    axes[1].set_ylabel("gap [m]")
    axes[2].set_ylabel("acceleration [m/s²]")
    axes[2].set_xlabel("time [s]")
    axes[0].legend(ncol=6, fontsize=7, loc="lower left")
    axes[0].set_title(title or "vehicle evolution (trucks dotted)")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def systems_plot(sysdf: pd.DataFrame, path: Path, title: str = "") -> None:
    """Local systems over time: count, CAVs controlled, cumulative formed/dissolved."""
    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = sysdf["t"]
    axes[0].step(t, sysdf["n_systems"], where="post", label="local systems", lw=1.6)
    axes[0].step(t, sysdf["n_multi_cav_systems"], where="post", label="with >1 CAV", lw=1.0)
    axes[0].step(t, sysdf["n_cav"], where="post", label="CAVs in network", lw=0.9, ls=":")
    axes[0].step(t, sysdf["n_controlled"], where="post", label="CAVs controlled", lw=1.0, ls="--")
    axes[0].set_ylabel("count [-]")
    axes[0].legend(fontsize=8, loc="upper left")
    axes[1].plot(t, sysdf["formed"].cumsum(), label="formed (cumulative)")
    axes[1].plot(t, sysdf["dissolved"].cumsum(), label="dissolved (cumulative)")
    axes[1].set_ylabel("systems [-]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(fontsize=8, loc="upper left")
    axes[0].set_title(title or "local systems")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
