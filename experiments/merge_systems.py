"""Local systems and oscillation metrics on the on-ramp merge network, per controller.

    python experiments/merge_systems.py [--controllers none lti_mpc] [--duration 90]
                                        [--model trained_models/adapkoopnet] [--out DIR]

Builds the network of ``own_loop_example.py`` (2-lane motorway, on-ramp, 250 m
acceleration lane; 60 % cars, 15 % trucks, 25 % CAVs of vType ``cav``), runs it through
``python -m koopsumo.run``'s code path (a ``sumo:`` scenario) once per controller, and
writes into ``DIR`` (default results/merge_systems): one run folder per controller (each
with systems.png, metrics.json, ...), ``compare.csv`` (one row per controller) and
``systems_compare.png`` (local systems over time, all controllers).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd
import yaml
from own_loop_example import build_network  # same folder

from koopsumo.metric_registry import keys

KEYS = keys(
    "v_std",
    "h_std",
    "v_std_mean_per_vehicle",
    "accel_std",
    "max_abs_accel",
    "min_gap",
    "min_ttc",
    "mean_speed",
    "collisions",
    "emergency_brakes",
    "safety_interventions",
    "solver_failures",
    "controller_errors",
    "systems_formed",
    "systems_dissolved",
    "n_systems_mean",
    "n_systems_max",
    "cav_takeovers",
    "cav_releases",
    "departed",
    "arrived",
    "wall_s",
)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--controllers", nargs="+", default=["none", "lti_mpc"])
    ap.add_argument("--duration", type=float, default=90.0, help="simulated time [s]")
    ap.add_argument("--warmup", type=float, default=20.0, help="metrics from this time on [s]")
    ap.add_argument("--model", help="trained_models/<name> for adapkooppc")
    ap.add_argument("--out", default="results/merge_systems")
    args = ap.parse_args(argv)

    from koopsumo.config import load_scenario
    from koopsumo.runtime import run_scenario

    out = Path(args.out)
    net = build_network(out / "network")
    rows, systems = [], {}
    for ctrl in args.controllers:
        params = {"model": str(Path(args.model).resolve())} if (args.model and ctrl == "adapkooppc") else {}
        yml = out / "network" / f"{ctrl}.yaml"
        yml.write_text(
            yaml.safe_dump(
                {
                    "name": f"merge_{ctrl}",
                    "seed": 1,
                    "duration": args.duration,
                    "controller": {"type": ctrl, "params": params},
                    "sumo": {
                        "config": net.name,
                        "cav": {"vtype": "cav"},
                        "communication_range": 150,
                        "warmup": args.warmup,
                    },
                }
            )
        )
        m = run_scenario(load_scenario(yml), out / ctrl, progress=False)
        rows.append({"controller": ctrl, **{k: m.get(k) for k in KEYS}})
        systems[ctrl] = pd.read_csv(out / ctrl / "systems.csv")
        print(
            f"{ctrl}: "
            + ", ".join(
                f"{k} {rows[-1][k]:.3g}" if isinstance(rows[-1][k], float) else f"{k} {rows[-1][k]}" for k in KEYS
            )
        )
    pd.DataFrame(rows).to_csv(out / "compare.csv", index=False, float_format="%.6g")
    _compare_plot(systems, out / "systems_compare.png")
    print(f"outputs: {out}")
    return 0


def _compare_plot(systems: dict[str, pd.DataFrame], path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    for ctrl, s in systems.items():
        axes[0].step(s["t"], s["n_systems"], where="post", label=ctrl)
        axes[1].plot(s["t"], s["formed"].cumsum(), label=f"{ctrl}: formed")
        axes[1].plot(s["t"], s["dissolved"].cumsum(), ls="--", label=f"{ctrl}: dissolved")
    axes[0].set_ylabel("local systems [-]")
    axes[1].set_ylabel("cumulative [-]")
    axes[1].set_xlabel("time [s]")
    for ax in axes:
        ax.legend(fontsize=8)
        ax.grid(alpha=0.3)
    axes[0].set_title("on-ramp merge: local systems over time")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


if __name__ == "__main__":
    sys.exit(main())
