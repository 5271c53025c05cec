"""The report's tables: headline metrics of runs against a baseline run, and the sweep
summary (mean, std, min, max over seeds per group and CAV share) against the baseline
group. Both are written as CSV beside the HTML."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

from koopsumo import metric_registry as registry
from koopsumo.metric_registry import METRICS, metric
from koopsumo.report.load import Run

#: (metrics.json key, label, unit) of the headline table, in order; missing keys are skipped
HEADLINE = tuple((k, metric(k).label, metric(k).unit) for k in registry.HEADLINE)

#: metrics compared as a difference in their unit, not in % (the registry's ``relative``
#: False: a controller's time per step against ``none``'s near-zero time is not a
#: percentage change)
ABSOLUTE = frozenset(k for k, m in METRICS.items() if not m.relative)


def flat_metrics(m: dict[str, Any]) -> dict[str, Any]:
    """metrics.json with the controller's total time as ``ctrl_total_median_ms``; the
    throughput is left out (None, shown as n/a) when no vehicle left the network (a
    platoon on the generated road never does: 0 veh/h would say nothing)."""
    out = dict(m)
    total = (m.get("controller_ms") or {}).get("total") or {}
    out["ctrl_total_median_ms"] = total.get("median")
    if _num(m.get("net_arrived")) == 0:
        out["net_throughput_veh_h"] = None
    return out


def _num(v: Any) -> float | None:
    try:
        f = float(v)
    except (TypeError, ValueError):
        return None
    return f if math.isfinite(f) else None


def delta_pct(value: float | None, base: float | None) -> float | None:
    if value is None or base is None or base == 0:
        return None
    return (value - base) / abs(base) * 100.0


def headline_table(runs: list[Run], baseline: Run) -> pd.DataFrame:
    """Long table: metric, label, unit, run, controller, partial, value, baseline,
    delta_pct (the change in % of the baseline run, wherever that run is in ``runs``),
    delta (value - baseline, in the unit; the only change given for :data:`ABSOLUTE`)."""
    base = flat_metrics(baseline.metrics)
    rows = []
    for key, label, unit in HEADLINE:
        if all(_num(flat_metrics(r.metrics).get(key)) is None for r in runs):
            continue
        for r in runs:
            v = _num(flat_metrics(r.metrics).get(key))
            b = _num(base.get(key))
            rows.append(
                {
                    "metric": key,
                    "label": label,
                    "unit": unit,
                    "run": r.name,
                    "controller": r.metrics.get("controller"),
                    "partial": bool(r.metrics.get("partial")),
                    "value": v,
                    "baseline": b,
                    "delta_pct": None if r is baseline or key in ABSOLUTE else delta_pct(v, b),
                    "delta": None if r is baseline or v is None or b is None else v - b,
                }
            )
    return pd.DataFrame(rows, columns=HEADLINE_COLUMNS)


HEADLINE_COLUMNS = [
    "metric",
    "label",
    "unit",
    "run",
    "controller",
    "partial",
    "value",
    "baseline",
    "delta_pct",
    "delta",
]


#: metrics of the sweep summary and curves: (results.csv column, label with unit)
SWEEP_METRICS = tuple((k, metric(k).axis_label) for k in registry.SWEEP_SUMMARY)


def baseline_group(df: pd.DataFrame, group: str) -> str | None:
    """The group of the baseline: one named ``none`` (or whose controller is none), else None."""
    names = [str(g) for g in df[group].dropna().unique()]
    if "none" in names:
        return "none"
    if "controller" in df:
        ctl = df.groupby(group)["controller"].first()
        hits = [str(g) for g, c in ctl.items() if c == "none"]
        if hits:
            return hits[0]
    return None


def sweep_table(df: pd.DataFrame, share: str | None, group: str) -> pd.DataFrame:
    """Per (group, share): n, and mean / std / min / max of each metric over the runs
    (seeds). ``<metric>_delta_pct`` (and ``_delta_pct_std``): the change against the
    baseline group, paired by seed where the table has a ``seed`` column (each run
    against the baseline runs of its own seed, then mean and std over the runs), else
    the group mean against the baseline mean; empty for the :data:`ABSOLUTE` metrics
    (timings: no percentage of ``none``'s near-zero time)."""
    keys = [group] + ([share] if share else [])
    mets = [m for m, _ in SWEEP_METRICS if m in df]
    extra = ["seed"] if "seed" in df and "seed" not in keys else []
    num = df[keys + extra + mets].copy()
    for m in mets:
        num[m] = pd.to_numeric(num[m], errors="coerce")
    agg = num.groupby(keys, sort=False)[mets].agg(["mean", "std", "min", "max"])
    agg.columns = [f"{m}_{s}" for m, s in agg.columns]
    agg.insert(0, "n", num.groupby(keys, sort=False).size())
    base = baseline_group(df, group)
    if base is None:
        return agg.reset_index()
    is_base = num[group].astype(str) == base
    if extra:
        ref = num[is_base].groupby("seed")[mets].mean().reindex(num["seed"]).to_numpy()
    else:
        ref = np.tile(num.loc[is_base, mets].mean().to_numpy(), (len(num), 1))
    with np.errstate(divide="ignore", invalid="ignore"):
        rel = pd.DataFrame((num[mets].to_numpy(float) - ref) / np.abs(ref) * 100.0, columns=mets, index=num.index)
    rel = rel.replace([np.inf, -np.inf], np.nan)
    rel[[m for m in mets if m in ABSOLUTE]] = np.nan
    for k in keys:
        rel[k] = num[k]
    d = rel.groupby(keys, sort=False)[mets].agg(["mean", "std"])
    for m in mets:
        agg[f"{m}_delta_pct"] = d[(m, "mean")]
        agg[f"{m}_delta_pct_std"] = d[(m, "std")]
    return agg.reset_index()
