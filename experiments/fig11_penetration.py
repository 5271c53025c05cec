"""Paper Fig. 11: AdapKoopPC at CAV penetration 0/10/20/30 % in the 50-vehicle system.

Runs ``sumo_scenarios/sweeps/penetration.yaml`` (seeds 1-3: three random arrangements)
and writes ``results/experiments/fig11_penetration/``: ``fig11_time_space.png`` (one
time-space diagram per penetration, seed 1), ``fig11_metrics.png`` (v_std, h_std vs
penetration, mean with min-max over seeds), ``fig11_per_vehicle.png`` (speed std along
the platoon), ``table.csv`` and ``table.md``. Paper's claims: at 0 % the wave
propagates upstream; at 10 % it gradually dissipates; at 20 % the oscillation is almost
gone; 30 % is very close to 20 % (saturation).

    python experiments/fig11_penetration.py [--quick] [--seeds 1 2 3] [--model ...]

:func:`report` is shared with the two extensions (unstable band, real leader).
"""

from __future__ import annotations

from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
import paperlib as pl

from koopsumo.metric_registry import keys, metric

EXP = "fig11_penetration"
#: registry metrics and the per-vehicle means paperlib adds (``v_std_veh``, ``h_std_veh``)
COLS = (
    *keys("v_std", "h_std"),
    "v_std_veh",
    "h_std_veh",
    *keys("max_abs_accel", "min_gap", "collisions", "safety_interventions", "solver_failures", "act_mean_ms", "wall_s"),
)


def metric_rows(agg: pd.DataFrame, key: str, key_name: str, fmt_key=lambda v: v) -> list[dict]:
    return [
        {
            key_name: fmt_key(r[key]),
            "v_std [m/s]": pl.fmt(r["v_std_mean"], r["v_std_min"], r["v_std_max"], 3),
            "h_std [m]": pl.fmt(r["h_std_mean"], r["h_std_min"], r["h_std_max"], 3),
            "per-vehicle v / h std [m/s, m]": f"{r['v_std_veh_mean']:.3f} / {r['h_std_veh_mean']:.3f}",
            "max abs a [m/s²]": pl.fmt(r["max_abs_accel_mean"], r["max_abs_accel_min"], r["max_abs_accel_max"], 2),
            "min gap [m]": pl.fmt(r["min_gap_mean"], r["min_gap_min"], r["min_gap_max"], 1),
            "collisions": f"{r['collisions_max']:.0f}",
            "safety interventions": f"{r['safety_interventions_mean']:.0f}",
            "solver failures": f"{r['solver_failures_mean']:.0f}",
            "controller ms/step": f"{r['act_mean_ms_mean']:.2f}",
            "n": int(r["n_runs"]),
        }
        for _, r in agg.iterrows()
    ]


def per_vehicle_plot(ax: plt.Axes, df: pd.DataFrame, key: str, fmt_key) -> None:
    """Mean (line) and min-max (band) over seeds of the per-vehicle speed std, head = 0."""
    pv = pl.per_vehicle_std(df)
    for value, g in df[df["status"].isin(["ok", "cached"])].groupby(key, sort=False):
        arr = np.array([pv[r] for r in g["run_id"] if r in pv])
        if not len(arr):
            continue
        x = np.arange(arr.shape[1])
        (line,) = ax.plot(x, arr.mean(0), label=fmt_key(value))
        ax.fill_between(x, arr.min(0), arr.max(0), color=line.get_color(), alpha=0.2)
    ax.set_xlabel("vehicle index (0 = head)")
    ax.set_ylabel("speed std [m/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)


def report(
    exp: str, df: pd.DataFrame, d: Path, title: str, notes: list[str], fig_prefix: str, t_from: float = 4.8
) -> pd.DataFrame:
    """Table, time-space panels, metrics-vs-penetration and per-vehicle plots of a
    penetration sweep (column ``vehicles.penetration``)."""
    key = "vehicles.penetration"
    pct = lambda v: f"{100 * float(v):.0f} %"  # noqa: E731
    df = pl.with_per_vehicle_std(df, t_from)
    agg = pl.spread(df, [key], COLS).sort_values(key)
    pl.write_tables(d, agg, metric_rows(agg, key, "penetration", pct), title, notes, df)
    runs = [(f"{pct(p)} CAVs", run) for p in sorted(df[key].unique()) if (run := pl.first_seed_run(df, **{key: p}))]
    pl.time_space_panels(runs, d / f"{fig_prefix}_time_space.png", f"{title} (seed 1)")
    fig, axes = plt.subplots(1, 3, figsize=(14, 3.8))
    x = 100 * agg[key].to_numpy(float)
    pl.errorbar_plot(axes[0], x, agg, "v_std", "measured")
    pl.errorbar_plot(axes[1], x, agg, "h_std", "measured", color="tab:green")
    axes[0].set_ylabel(metric("v_std").axis_label)
    axes[1].set_ylabel(metric("h_std").axis_label)
    for ax in axes[:2]:
        ax.set_xlabel("CAV penetration [%]")
        ax.grid(alpha=0.3)
    per_vehicle_plot(axes[2], df, key, pct)
    fig.suptitle(f"{title}: mean, min-max over seeds", fontsize=10)
    fig.tight_layout()
    fig.savefig(d / f"{fig_prefix}_metrics.png", dpi=110)
    plt.close(fig)
    return agg


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("penetration", args)
    df = pl.run(EXP, raw, folder, args)
    report(
        EXP,
        df,
        pl.exp_dir(EXP, args),
        "Fig. 11 — AdapKoopPC vs CAV penetration (50 vehicles)",
        notes + ["0 %: no CAV, so the controller is 'none'"],
        "fig11",
    )


if __name__ == "__main__":
    main()
