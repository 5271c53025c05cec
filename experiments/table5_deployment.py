"""Paper Table 5: 50 vehicles of which 20 are CAVs (and 10 trucks); AdapKoopPC deployed
on 0..20 of the CAVs drawn at random (``vehicles.deployed``; the others drive as car
HDVs). v_std and h_std over all followers after t = 4.8 s.

Runs ``sumo_scenarios/sweeps/deployment.yaml`` (seeds 1-3) and writes
``results/experiments/table5_deployment/``: ``table5_deployment.png`` (measured mean
with min-max band beside the paper's values), ``table.csv``, ``table.md``. Paper: v_std
3.30 -> 1.58 m/s and h_std 8.34 -> 3.89 m at 15 controllers (-52.12 %, -53.36 %),
converged from about 15.

    python experiments/table5_deployment.py [--quick] [--deployed 0 5 10 15 20] [--model ...]
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import paperlib as pl
from fig11_penetration import COLS

from koopsumo.metric_registry import metric

EXP = "table5_deployment"
KEY = "vehicles.deployed"
#: paper Table 5: deployed -> (v_std [m/s], h_std [m])
PAPER = {
    0: (3.30, 8.34),
    1: (2.28, 5.55),
    2: (2.18, 5.47),
    3: (2.16, 5.65),
    4: (2.07, 5.48),
    5: (2.04, 5.55),
    6: (1.85, 4.85),
    7: (1.84, 4.86),
    8: (1.65, 4.15),
    9: (1.61, 3.99),
    10: (1.61, 3.98),
    11: (1.59, 3.92),
    12: (1.60, 3.94),
    13: (1.58, 3.89),
    14: (1.58, 3.88),
    15: (1.58, 3.89),
    16: (1.59, 3.86),
    17: (1.59, 3.84),
    18: (1.59, 3.83),
    19: (1.59, 3.83),
    20: (1.59, 3.81),
}
QUICK_DEPLOYED = [0, 5, 20]


def main() -> None:
    p = pl.parser(__doc__)
    p.add_argument("--deployed", type=int, nargs="+", help="controller counts (default 0..20; --quick: 0 5 20)")
    args = p.parse_args()
    deployed = args.deployed or (QUICK_DEPLOYED if args.quick else None)
    raw, folder, notes = pl.prepare("deployment", args, grid={KEY: deployed} if deployed else None)
    df = pl.run(EXP, raw, folder, args)
    d = pl.exp_dir(EXP, args)
    df = pl.with_per_vehicle_std(df, 4.8)
    agg = pl.spread(df, [KEY], COLS).sort_values(KEY)
    base = agg[agg[KEY] == 0]
    v0 = float(base["v_std_mean"].iloc[0]) if len(base) else float("nan")
    h0 = float(base["h_std_mean"].iloc[0]) if len(base) else float("nan")
    rows = []
    for _, r in agg.iterrows():
        n = int(r[KEY])
        pv, ph = PAPER.get(n, (float("nan"), float("nan")))
        rows.append(
            {
                "controllers": n,
                "v_std [m/s]": pl.fmt(r["v_std_mean"], r["v_std_min"], r["v_std_max"], 2),
                "paper v_std": f"{pv:.2f}",
                "h_std [m]": pl.fmt(r["h_std_mean"], r["h_std_min"], r["h_std_max"], 2),
                "paper h_std": f"{ph:.2f}",
                "per-vehicle v / h std": f"{r['v_std_veh_mean']:.2f} / {r['h_std_veh_mean']:.2f}",
                "v_std change vs 0": f"{100 * (r['v_std_mean'] / v0 - 1):+.1f} %",
                "paper v_std change": f"{100 * (pv / PAPER[0][0] - 1):+.1f} %",
                "h_std change vs 0": f"{100 * (r['h_std_mean'] / h0 - 1):+.1f} %",
                "paper h_std change": f"{100 * (ph / PAPER[0][1] - 1):+.1f} %",
                "collisions": f"{r['collisions_max']:.0f}",
                "n": int(r["n_runs"]),
            }
        )
    pl.write_tables(
        d,
        agg,
        rows,
        "Table 5 — number of deployed controllers (20 CAVs of 50 vehicles)",
        notes + ["change vs 0: relative to this table's 0-controller mean (paper: to its 0 row)"],
        df,
    )
    fig, axes = plt.subplots(1, 2, figsize=(11, 3.8))
    x = agg[KEY].to_numpy(float)
    for ax, m, k in zip(axes, ("v_std", "h_std"), (0, 1), strict=True):
        lab = metric(m).axis_label
        ax.plot(x, agg[f"{m}_mean"], marker="o", label="measured (mean)")
        ax.fill_between(x, agg[f"{m}_min"], agg[f"{m}_max"], alpha=0.25, label="measured min-max over seeds")
        ax.plot(list(PAPER), [v[k] for v in PAPER.values()], "k--", marker="x", label="paper Table 5")
        ax.set_xlabel("deployed controllers")
        ax.set_ylabel(lab)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Table 5: 50 vehicles, 20 CAVs, AdapKoopPC on a random subset", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / f"{EXP}.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
