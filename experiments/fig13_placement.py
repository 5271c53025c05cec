"""Paper Fig. 13: 10 % CAVs (5 of 50) placed at the front, middle, rear, uniformly, and
at random (reference), AdapKoopPC with full communication.

Runs ``sumo_scenarios/sweeps/placement.yaml`` and writes
``results/experiments/fig13_placement/``: ``fig13_time_space.png`` (seed 1),
``fig13_metrics.png`` (bars: mean, min-max over seeds), ``table.csv``, ``table.md``.
Paper's claims: front works best (close to the 20 % random case); middle and rear are
worse; uniform is better than middle and rear.

    python experiments/fig13_placement.py [--quick] [--seeds 1 2 3] [--model ...]
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import paperlib as pl
from fig11_penetration import COLS, metric_rows

from koopsumo.metric_registry import metric

EXP = "fig13_placement"
KEY = "vehicles.placement"


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("placement", args)
    df = pl.run(EXP, raw, folder, args)
    d = pl.exp_dir(EXP, args)
    df = pl.with_per_vehicle_std(df, 4.8)
    agg = pl.spread(df, [KEY], COLS)
    pl.write_tables(
        d,
        agg,
        metric_rows(agg, KEY, "placement"),
        "Fig. 13 — CAV placement at 10 % (50 vehicles)",
        notes + ["front/middle/rear/uniform fix the CAV slots; the seed changes the truck positions"],
        df,
    )
    runs = [(f"{p}", run) for p in dict.fromkeys(df[KEY]) if (run := pl.first_seed_run(df, **{KEY: p}))]
    pl.time_space_panels(runs, d / "fig13_time_space.png", "Fig. 13: CAV placement, 10 % (seed 1)")
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    x = np.arange(len(agg))
    for ax, m in zip(axes, ("v_std", "h_std"), strict=True):
        mean, lo, hi = (agg[f"{m}_{s}"].to_numpy(float) for s in ("mean", "min", "max"))
        ax.bar(x, mean, alpha=0.7)
        ax.errorbar(x, mean, yerr=[mean - lo, hi - mean], fmt="none", ecolor="k", capsize=4)
        ax.set_xticks(x, agg[KEY])
        ax.set_ylabel(metric(m).axis_label)
        ax.grid(alpha=0.3, axis="y")
    fig.suptitle("Fig. 13: mean, min-max over seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / "fig13_metrics.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
