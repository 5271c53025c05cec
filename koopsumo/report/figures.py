"""Figures of the comparison report, each returned as PNG bytes (matplotlib, Agg).

Speeds are coloured with :data:`koopsumo.plots.SPEED_CMAP` (red = slow, green = fast)
on one colour scale across the runs of a figure, so that colours compare.
"""

from __future__ import annotations

import io

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
import pandas as pd

from koopsumo.plots import SPEED_CMAP, draw_time_space
from koopsumo.report.load import Run

#: most edges shown in an edge speed heat map (the corridor first, then the busiest)
MAX_HEAT_EDGES = 40


def _png(fig: plt.Figure) -> bytes:
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=90)
    plt.close(fig)
    return buf.getvalue()


def _grid(n: int, w: float = 5.2, h: float = 3.8, ncols: int = 3) -> tuple[plt.Figure, np.ndarray]:
    ncols = max(1, min(ncols, n))
    nrows = int(np.ceil(n / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(w * ncols, h * nrows), squeeze=False, layout="constrained")
    for ax in axes.flat[n:]:
        ax.set_visible(False)
    return fig, axes


def _position(run: Run) -> tuple[pd.DataFrame, str]:
    """Rows with a position ``x`` [m] and the panel title (own network: along the corridor)."""
    tr = run.traj
    if run.own_network and "x_corridor" in tr:
        route = " → ".join(e for e, _ in run.corridor[:5]) + (" …" if len(run.corridor) > 5 else "")
        return tr.assign(x=tr["x_corridor"]).dropna(subset=["x"]), f"{run.label}\nalong {route}"
    return tr.assign(x=tr["pos"]), run.label


def time_space(runs: list[Run]) -> bytes:
    """Speed-coloured time-space diagrams side by side (shared colour scale)."""
    data = [_position(r) for r in runs]
    v_all = np.concatenate([d["speed"].to_numpy(float) for d, _ in data if len(d)] or [np.zeros(1)])
    own = any(r.own_network for r in runs)
    vmin = 0.0 if own else max(0.0, float(np.floor(np.nanmin(v_all))))
    vmax = float(np.ceil(np.nanmax(v_all))) if len(v_all) else 1.0
    fig, axes = _grid(len(runs), w=6.0, h=4.3, ncols=min(3, len(runs)))
    lc = None
    for ax, run, (d, title) in zip(axes.flat, runs, data, strict=False):
        lc = draw_time_space(
            ax, d["t"], d["x"], d["speed"], d["id"], vmin=vmin, vmax=vmax, lw=0.6 if run.own_network else 1.1
        )
        ax.set_title(title, fontsize=9)
    if lc is not None:
        fig.colorbar(lc, ax=list(axes.flat[: len(runs)]), label="speed [m/s]", shrink=0.9)
    return _png(fig)


def _per_vehicle_std(run: Run) -> tuple[np.ndarray, np.ndarray, str]:
    m = run.metrics
    if not run.own_network and m.get("v_std_per_vehicle"):
        y = np.asarray(m["v_std_per_vehicle"], float)
        return np.arange(len(y)), y, "vehicle index along the platoon (0 = head)"
    tr = run.traj
    since = float(m.get("metrics_from_s", 0.0) or 0.0)
    after = tr[tr["t"] >= since - 1e-9]
    first = tr.groupby("id")["t"].min().sort_values()
    std = after.groupby("id")["speed"].std(ddof=0).reindex(first.index).dropna()
    return np.arange(len(std)), std.to_numpy(float), "vehicle, in order of appearance"


def speed_std_along(runs: list[Run]) -> bytes:
    """Per-vehicle speed std: along the platoon (generated road) or by departure order."""
    fig, ax = plt.subplots(figsize=(9, 4.2))
    xlabel = ""
    for run in runs:
        x, y, xlabel = _per_vehicle_std(run)
        many = len(y) > 80
        ax.plot(x, y, marker="" if many else "o", ms=3, lw=0.8 if many else 1.4, label=run.label, alpha=0.85)
    ax.set_xlabel(xlabel)
    ax.set_ylabel("speed std per vehicle [m/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return _png(fig)


def evolution(runs: list[Run]) -> bytes:
    """Speed (top) and gap (bottom) over time per run: each vehicle (CAVs blue) for a
    platoon; median and 10-90 % band over vehicles for a network."""
    fig, axes = plt.subplots(2, len(runs), figsize=(5.2 * len(runs), 6.2), squeeze=False, sharex="col")
    for j, run in enumerate(runs):
        tr = run.traj
        for i, col in enumerate(("speed", "gap")):
            ax = axes[i, j]
            if col not in tr:
                continue
            if tr["id"].nunique() <= 60:
                for _vid, g in tr.groupby("id", sort=False):
                    role = g["role"].iloc[0]
                    style = {
                        "head": dict(color="goldenrod", lw=1.6, ls="--"),
                        "cav": dict(color="tab:blue", lw=1.5),
                    }.get(role, dict(color="0.6", lw=0.7))
                    ax.plot(g["t"], g[col], **style)
            else:
                q = tr.groupby("t")[col].quantile([0.1, 0.5, 0.9]).unstack()
                ax.fill_between(q.index, q[0.1], q[0.9], color="0.8", label="10-90 %")
                ax.plot(q.index, q[0.5], color="k", lw=1.0, label="median")
                cav = tr[tr["role"] == "cav"].groupby("t")[col].median()
                ax.plot(cav.index, cav.to_numpy(), color="tab:blue", lw=0.9, label="median, CAVs")
                ax.legend(fontsize=7, loc="lower left")
            ax.set_ylabel("speed [m/s]" if col == "speed" else "gap [m]")
            ax.grid(alpha=0.3)
        axes[0, j].set_title(run.label, fontsize=9)
        axes[1, j].set_xlabel("time [s]")
    fig.tight_layout()
    return _png(fig)


def edge_heatmap(run: Run) -> bytes | None:
    """Mean edge speed per edgeData interval (rows: edges, corridor first; columns: time)."""
    e = run.edges_t
    if not len(e) or "speed_m_s" not in e:
        return None
    corr = [c for c, _ in run.corridor]
    busy = e.groupby("edge")["sampled_s"].sum().sort_values(ascending=False).index.tolist()
    edges = (corr + [x for x in busy if x not in corr])[:MAX_HEAT_EDGES]
    piv = e.pivot_table(index="edge", columns="begin", values="speed_m_s", aggfunc="mean").reindex(edges)
    fig, ax = plt.subplots(figsize=(10, 1.2 + 0.28 * len(edges)))
    begins = piv.columns.to_numpy(float)
    step = float(np.median(np.diff(begins))) if len(begins) > 1 else 1.0
    im = ax.imshow(
        piv.to_numpy(float),
        aspect="auto",
        cmap=SPEED_CMAP,
        vmin=0.0,
        extent=(begins.min(), begins.max() + step, len(edges) - 0.5, -0.5),
        interpolation="nearest",
    )
    ax.set_yticks(range(len(edges)))
    ax.set_yticklabels(edges, fontsize=7)
    ax.set_xlabel("time [s]")
    ax.set_title(f"{run.label}: edge speed (SUMO edgeData, {step:g} s intervals; blank: no vehicle)", fontsize=9)
    fig.colorbar(im, ax=ax, label="speed [m/s]")
    fig.tight_layout()
    return _png(fig)


def sweep_curves(df: pd.DataFrame, share: str, group: str, metrics: list[tuple[str, str]]) -> bytes:
    """Metric against CAV share, mean over seeds with min-max band, one line per group;
    a group run at a single share (the baseline) is drawn as a horizontal line."""
    mets = [(m, lab) for m, lab in metrics if m in df and pd.to_numeric(df[m], errors="coerce").notna().any()]
    fig, axes = _grid(len(mets), w=4.6, h=3.4, ncols=3)
    for ax, (m, lab) in zip(axes.flat, mets, strict=False):
        xs = pd.to_numeric(df[share], errors="coerce")
        lo_x, hi_x = float(np.nanmin(xs)), float(np.nanmax(xs))
        for name, g in df.groupby(group, sort=False):
            y = pd.to_numeric(g[m], errors="coerce")
            st = y.groupby(pd.to_numeric(g[share], errors="coerce")).agg(["mean", "min", "max", "count"])
            x = st.index.to_numpy(float) * 100.0
            if len(st) == 1:
                ax.axhline(st["mean"].iloc[0], ls="--", color="k", lw=1, label=f"{name} ({x[0]:g} %)")
                ax.axhspan(st["min"].iloc[0], st["max"].iloc[0], color="k", alpha=0.08)
                continue
            (line,) = ax.plot(x, st["mean"], marker="o", label=str(name))
            ax.fill_between(x, st["min"], st["max"], color=line.get_color(), alpha=0.15)
        ax.set_xlim(lo_x * 100 - 2, hi_x * 100 + 2)
        ax.set_xlabel("CAV share [%]")
        ax.set_ylabel(lab, fontsize=8)
        ax.grid(alpha=0.3)
    if mets:
        axes.flat[0].legend(fontsize=7)
    return _png(fig)
