"""A sweep's runs paired against ``none`` with the same seed: per-seed changes and mean ± std.

    python experiments/paired_table.py results/sweeps/bottleneck
    python experiments/paired_table.py results/sweeps/city --metrics net_travel_time_mean_s net_stops_mean

Reads the sweep's ``results.csv``; each run of a controller other than ``none`` is paired
with the ``none`` run of the same ``seed`` (and the same value of every other varied key
except ``controller.type``, the CAV share keys and the controller's parameters, whose
varied values label the row); the change of each metric is
``100 (x / x_none - 1)`` [%], or ``x - x_none`` in its unit for a metric that
koopsumo/metric_registry.py marks not ``relative`` (the timings). Printed as one markdown table: a row per seed, then
``mean ± std`` (sample std over seeds) per controller and CAV share, with the solver
failures, safety-filter interventions and collisions of each run.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from koopsumo import metric_registry as registry

DEFAULT_METRICS = registry.keys("net_throughput_veh_h", "v_std", "net_fuel_g_per_vkm", "net_travel_time_mean_s")
SHARE_KEYS = ("sumo.cav.share", "vehicles.penetration")
COUNTS = registry.keys("solver_failures", "safety_interventions", "collisions")


def variant(r: pd.Series) -> str:
    """The run's varied controller parameters (``controller.params.*`` columns), or ``-``."""
    pre = "controller.params."
    cells = [
        f"{c.removeprefix(pre)}={r[c]:g}" if isinstance(r[c], float) else f"{c.removeprefix(pre)}={r[c]}"
        for c in r.index
        if c.startswith(pre) and not pd.isna(r[c])
    ]
    return ", ".join(cells) or "-"


def _relative(m: str) -> bool:
    """A change in % (True for a column the registry does not know)."""
    return registry.METRICS[m].relative if m in registry.METRICS else True


def _change(x: float, base: float, m: str) -> float:
    return 100.0 * (x / base - 1.0) if _relative(m) else x - base


def _unit(m: str) -> str:
    return " %" if _relative(m) else f" {registry.METRICS[m].unit}"


def paired(df: pd.DataFrame, metrics: tuple[str, ...]) -> pd.DataFrame:
    """One row per non-``none`` run: its keys, the change of each metric [%], its counts."""
    df = df[df["status"].isin(["ok", "cached"])]
    shares = [k for k in SHARE_KEYS if k in df.columns]
    first_metric = list(df.columns).index(registry.RESULT_COLUMNS[0])
    keys = [c for c in df.columns[3:first_metric] if c not in ("controller.type", *shares)]
    base = df[df["controller.type"] == "none"].set_index(keys)
    rows = []
    for _, r in df[df["controller.type"] != "none"].iterrows():
        k = tuple(r[c] for c in keys) if len(keys) > 1 else r[keys[0]]
        if k not in base.index:
            continue
        b = base.loc[k]
        row = {"controller": r["controller.type"], "params": variant(r), **{s: r[s] for s in shares}}
        row.update({c: r[c] for c in keys})
        row.update({m: _change(float(r[m]), float(b[m]), m) for m in metrics})
        row.update({c: r.get(c, 0) for c in COUNTS})
        rows.append(row)
    return pd.DataFrame(rows)


def markdown(p: pd.DataFrame, metrics: tuple[str, ...]) -> str:
    group = [c for c in ("controller", "params", *SHARE_KEYS) if c in p.columns]
    seed_cols = [c for c in p.columns if c not in (*group, *metrics, *COUNTS)]
    cols = [*group, *seed_cols, *metrics, *COUNTS]
    out = ["| " + " | ".join(cols) + " |", "|" + "---|" * len(cols)]
    for g, d in p.groupby(group, sort=False):
        g = g if isinstance(g, tuple) else (g,)
        for _, r in d.iterrows():
            cells = [str(x) for x in g] + [str(r[c]) for c in seed_cols]
            cells += [f"{r[m]:+.1f}{_unit(m)}" for m in metrics] + [str(int(r[c])) for c in COUNTS]
            out.append("| " + " | ".join(cells) + " |")
        cells = [str(x) for x in g] + ["mean ± std"] + [""] * (len(seed_cols) - 1)
        cells += [f"{d[m].mean():+.1f} ± {d[m].std(ddof=1):.1f}{_unit(m)}" if len(d) > 1 else "" for m in metrics]
        out.append("| " + " | ".join(cells + [""] * len(COUNTS)) + " |")
    return "\n".join(out) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("sweep", type=Path, help="a sweep's results folder (holds results.csv)")
    ap.add_argument("--metrics", nargs="+", default=list(DEFAULT_METRICS))
    a = ap.parse_args(argv)
    csv = a.sweep / "results.csv"
    if not csv.is_file():
        print(f"paired_table: {csv} not found; give a sweep's results folder", file=sys.stderr)
        return 2
    df = pd.read_csv(csv)
    missing = [m for m in a.metrics if m not in df.columns]
    if missing:
        print(f"paired_table: metrics {missing} not in {csv}; allowed: {list(df.columns[6:])}", file=sys.stderr)
        return 2
    p = paired(df, tuple(a.metrics))
    if p.empty:
        print(f"paired_table: no run in {csv} has a finished none run with the same seed", file=sys.stderr)
        return 2
    print(markdown(p, tuple(a.metrics)), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main())
