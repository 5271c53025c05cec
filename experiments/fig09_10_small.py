"""Paper Figs. 9-10: speed, gap and acceleration of every vehicle of the small system,
one panel per controller (seed 1; the small arrangement is fixed).

Reuses the runs of ``sumo_scenarios/sweeps/small_controllers.yaml`` (shared with Table 4).
Writes ``results/experiments/fig09_10_small/``: ``fig09_speed.png``, ``fig10_gap.png``,
``fig10_accel.png``, and a table with the numbers behind the paper's reading of the
figures: per controller v_std, h_std, the gap range of HDV 2 (the first HDV behind the
first CAV; paper, uncontrolled: 33 -> 72 m), the gap range of the HDVs behind CAV 6
(paper: 30-60 m uncontrolled, 40-50 m with AdapKoopPC) and the acceleration range of
the followers (paper, AdapKoopPC: about -0.25..0.25 m/s^2), all after t = 4.8 s, as
mean [min, max] over seeds.

    python experiments/fig09_10_small.py [--quick] [--model trained_models/adapkoopnet]
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import paperlib as pl

EXP = "fig09_10_small"
T_DIST = 4.8


def _shape(df: pd.DataFrame, t_dist: float) -> dict[str, float]:
    after = df[df["t"] >= t_dist]
    fol = after[after["role"] != "head"]
    order = list(dict.fromkeys(df["id"]))
    h2 = after[after["id"] == order[2]]["gap"]  # index 2: the vehicle behind vehicle 1 (the first CAV)
    cav_idx = [i for i, vid in enumerate(order) if df[df["id"] == vid]["role"].iloc[0] == "cav"]
    rear = after[after["id"].isin(order[cav_idx[1] + 1 :])] if len(cav_idx) > 1 else after.iloc[:0]
    return {
        "hdv2_gap_min": h2.min(),
        "hdv2_gap_max": h2.max(),
        "rear_gap_min": rear["gap"].min() if len(rear) else np.nan,
        "rear_gap_max": rear["gap"].max() if len(rear) else np.nan,
        "accel_min": fol["accel"].min(),
        "accel_max": fol["accel"].max(),
    }


def _panels(runs: list[tuple[str, pd.DataFrame]], col: str, ylabel: str, path, title: str) -> None:
    ncols = min(3, len(runs))
    nrows = int(np.ceil(len(runs) / ncols))
    fig, axes = plt.subplots(nrows, ncols, figsize=(5 * ncols, 3.4 * nrows), sharey=True, squeeze=False)
    for ax in list(axes.flat)[len(runs) :]:
        ax.axis("off")
    for ax, (label, tr) in zip(axes.flat, runs, strict=False):
        cav_colors = iter(["tab:blue", "tab:orange", "tab:green", "tab:purple"])
        for vid, g in tr.groupby("id", sort=False):
            role = g["role"].iloc[0]
            if role == "head":
                if col == "gap":
                    continue
                kw = dict(color="gold", ls="--", lw=1.8)
            elif role == "cav":
                kw = dict(color=next(cav_colors, "tab:blue"), lw=2.2)
            else:
                kw = dict(color="0.45", lw=0.8, ls=":" if g["type"].iloc[0] == "truck" else "-")
            ax.plot(g["t"], g[col], label=vid, **kw)
        ax.set_title(label, fontsize=10)
        ax.set_xlabel("time [s]")
        ax.grid(alpha=0.3)
    for ax in axes[:, 0]:
        ax.set_ylabel(ylabel)
    axes[0][0].legend(fontsize=6, ncol=2)
    fig.suptitle(title + " (head dashed, CAVs thick, trucks dotted)", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("small_controllers", args)
    df = pl.run("table4_timing", raw, folder, args)  # the same sweep (and table) as Table 4
    d = pl.exp_dir(EXP, args)
    shapes = []
    for _, r in df[df["status"].isin(["ok", "cached"])].iterrows():
        shapes.append({"label": r["label"], "seed": r["seed"], **_shape(pl.trajectories(r["out_dir"]), T_DIST)})
    sh = pd.DataFrame(shapes)
    keys = ["hdv2_gap_min", "hdv2_gap_max", "rear_gap_min", "rear_gap_max", "accel_min", "accel_max"]
    agg = pl.spread(
        df.merge(sh, on=["label", "seed"], how="left"), ["label"], ("v_std", "h_std", "max_abs_accel", "min_gap", *keys)
    )
    rows = [
        {
            "controller": r["label"],
            "v_std [m/s]": pl.fmt(r["v_std_mean"], r["v_std_min"], r["v_std_max"], 3),
            "h_std [m]": pl.fmt(r["h_std_mean"], r["h_std_min"], r["h_std_max"], 3),
            "HDV 2 gap range [m]": f"{r['hdv2_gap_min_mean']:.1f} .. {r['hdv2_gap_max_mean']:.1f}",
            "gaps behind CAV 6 [m]": f"{r['rear_gap_min_mean']:.1f} .. {r['rear_gap_max_mean']:.1f}",
            "follower accel range [m/s²]": f"{r['accel_min_mean']:.2f} .. {r['accel_max_mean']:.2f}",
            "min gap [m]": f"{r['min_gap_mean']:.1f}",
            "n": int(r["n_runs"]),
        }
        for _, r in agg.iterrows()
    ]
    pl.write_tables(
        d,
        agg,
        rows,
        "Figs. 9-10 — small system evolution per controller (after t = 4.8 s)",
        notes + ["ranges: mean over seeds of each run's min and max"],
        df,
    )
    runs = [
        (label, pl.trajectories(run))
        for label in dict.fromkeys(df["label"])
        if (run := pl.first_seed_run(df, label=label))
    ]
    _panels(runs, "speed", "speed [m/s]", d / "fig09_speed.png", "Fig. 9: speed evolution")
    _panels(runs, "gap", "gap [m]", d / "fig10_gap.png", "Fig. 10: gap (headway) evolution")
    _panels(runs, "accel", "acceleration [m/s²]", d / "fig10_accel.png", "acceleration evolution")


if __name__ == "__main__":
    main()
