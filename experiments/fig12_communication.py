"""Paper Fig. 12: communication range degraded to the follower only
(``controller.params.systems.communication: follower_only``) at 10/20/30 % penetration, beside
full communication at the same penetrations and arrangements.

Runs ``sumo_scenarios/sweeps/communication.yaml`` (its full-communication runs are the
Fig. 11 runs, shared through the run cache) and writes
``results/experiments/fig12_communication/``: ``fig12_time_space.png`` (row 1 full,
row 2 follower only; seed 1), ``fig12_metrics.png`` (v_std, h_std vs penetration for
both modes, min-max over seeds), ``table.csv``, ``table.md``. Paper's claims: follower
only still damps the wave clearly (vs 0 %), slightly worse than full communication at
10 % and 20 %; at 30 % smooth, close to saturation.

    python experiments/fig12_communication.py [--quick] [--seeds 1 2 3] [--model ...]
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import paperlib as pl
from fig11_penetration import COLS, metric_rows

from koopsumo.metric_registry import metric

EXP = "fig12_communication"
KEY = "vehicles.penetration"


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("communication", args)
    df = pl.run(EXP, raw, folder, args)
    d = pl.exp_dir(EXP, args)
    df = pl.with_per_vehicle_std(df, 4.8)
    agg = pl.spread(df, ["label", KEY], COLS).sort_values(["label", KEY])
    agg["case"] = agg["label"] + " @ " + (100 * agg[KEY]).round().astype(int).astype(str) + " %"
    pl.write_tables(
        d,
        agg,
        metric_rows(agg, "case", "communication @ penetration"),
        "Fig. 12 — full vs follower-only communication (50 vehicles)",
        notes,
        df,
    )
    pens = sorted(df[KEY].unique())
    runs = [
        (f"{mode}, {100 * p:.0f} % CAVs", run)
        for mode in ("full", "follower_only")
        for p in pens
        if (run := pl.first_seed_run(df, label=mode, **{KEY: p}))
    ]
    pl.time_space_panels(runs, d / "fig12_time_space.png", "Fig. 12: communication range (seed 1)", ncols=len(pens))
    fig, axes = plt.subplots(1, 2, figsize=(10, 3.8))
    for mode, g in agg.groupby("label", sort=False):
        x = 100 * g[KEY].to_numpy(float)
        pl.errorbar_plot(axes[0], x, g, "v_std", mode)
        pl.errorbar_plot(axes[1], x, g, "h_std", mode)
    for ax, m in zip(axes, ("v_std", "h_std"), strict=True):
        ax.set_xlabel("CAV penetration [%]")
        ax.set_ylabel(metric(m).axis_label)
        ax.grid(alpha=0.3)
        ax.legend()
    fig.suptitle("Fig. 12: mean, min-max over seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / "fig12_metrics.png", dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    main()
