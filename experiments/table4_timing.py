"""Paper Table 4: controller computation time per step on the small (10-vehicle) system.

Runs sweep ``sumo_scenarios/sweeps/small_controllers.yaml`` (none, basic_mpc, lti_mpc,
deep_lcc, adapkooppc; seeds 1-3) and writes ``results/experiments/table4_timing/``:
``table.csv``, ``table.md`` and ``table4_timing.png``. The main number is the wall time
of the controller's ``act`` call as the runner measures it (the same clock for every
controller, all of encode + assemble + solve + bookkeeping); the controller's own
``total`` (median, p99) is listed beside it. Paper: LTI-MPC 0.004 s, DeeP-LCC 0.326 s,
AdapKoopPC 0.009 s per step (MATLAB quadprog / SciPy SLSQP on an Apple M2).

    python experiments/table4_timing.py [--quick] [--seeds 1 2 3] [--model trained_models/adapkoopnet]
"""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
import paperlib as pl

from koopsumo.metric_registry import keys

EXP = "table4_timing"
#: paper Table 4 [s per step]
PAPER_S = {"lti_mpc": 0.004, "deep_lcc": 0.326, "adapkooppc": 0.009}
METRICS = keys(
    "act_mean_ms",
    "act_p99_ms",
    "ctrl_total_median_ms",
    "ctrl_total_p99_ms",
    "v_std",
    "h_std",
    "solver_failures",
    "safety_interventions",
    "wall_s",
)


def main() -> None:
    args = pl.parser(__doc__).parse_args()
    raw, folder, notes = pl.prepare("small_controllers", args)
    df = pl.run(EXP, raw, folder, args)
    agg = pl.spread(df, ["label"], METRICS)
    d = pl.exp_dir(EXP, args)
    rows = []
    for _, r in agg.iterrows():
        paper = PAPER_S.get(r["label"])
        rows.append(
            {
                "controller": r["label"],
                "time per step, mean [ms]": pl.fmt(
                    r["act_mean_ms_mean"], r["act_mean_ms_min"], r["act_mean_ms_max"], 3
                ),
                "p99 [ms]": pl.fmt(r["act_p99_ms_mean"], r["act_p99_ms_min"], r["act_p99_ms_max"], 2),
                "controller total median / p99 [ms]": (
                    f"{r['ctrl_total_median_ms_mean']:.3f} / {r['ctrl_total_p99_ms_mean']:.2f}"
                ),
                "paper [ms]": f"{paper * 1e3:g}" if paper else "—",
                "v_std [m/s]": pl.fmt(r["v_std_mean"], r["v_std_min"], r["v_std_max"], 3),
                "h_std [m]": pl.fmt(r["h_std_mean"], r["h_std_min"], r["h_std_max"], 3),
                "solver failures": f"{r['solver_failures_mean']:.0f}",
                "n": int(r["n_runs"]),
            }
        )
    duration = raw["set"].get("duration", 180)
    pl.write_tables(
        d, agg, rows, f"Table 4 — controller time per step, small system ({duration:g} s per run)", notes, df
    )
    fig, ax = plt.subplots(figsize=(7, 4))
    x = np.arange(len(agg))
    m = agg["act_mean_ms_mean"].to_numpy(float)
    lo, hi = agg["act_mean_ms_min"].to_numpy(float), agg["act_mean_ms_max"].to_numpy(float)
    ax.bar(x, m, color="tab:blue", alpha=0.7, label="measured mean (min-max over seeds)")
    ax.errorbar(x, m, yerr=[m - lo, hi - m], fmt="none", ecolor="k", capsize=4)
    ax.scatter(x, agg["act_p99_ms_mean"], marker="_", s=300, color="tab:red", label="measured p99", zorder=3)
    px = [i for i, c in enumerate(agg["label"]) if c in PAPER_S]
    ax.scatter(
        px,
        [PAPER_S[agg["label"][i]] * 1e3 for i in px],
        marker="*",
        s=120,
        color="tab:orange",
        label="paper Table 4",
        zorder=4,
    )
    ax.axhline(120, color="gray", ls="--", lw=1, label="step dt = 120 ms")
    ax.set_xticks(x, agg["label"])
    ax.set_yscale("log")
    ax.set_ylabel("controller time per step [ms]")
    ax.set_title("Table 4: computation time per step (small system)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(d / f"{EXP}.png", dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    main()
