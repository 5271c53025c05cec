"""Network metrics from the parsed SUMO outputs: per vehicle, per group, per edge, the
totals, and network_metrics.json with its CSVs; see :mod:`koopsumo.netmetrics`."""

from __future__ import annotations

import json
import math
import os
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.netmetrics.sumo_files import (
    BY_DURATION,
    BY_SAMPLED,
    EDGE_FIELDS,
    EDGEDATA,
    FUEL_DENSITY_G_PER_L,
    TRIPINFO,
    config_tripinfo,
    read_edgedata,
    read_edgedata_empty,
    read_tripinfo,
    read_tripinfo_empty,
)


def _roles(traj: pd.DataFrame) -> pd.DataFrame:
    """Per vehicle id: role, model class and (where known) vClass from the trajectories."""
    if traj is None or not len(traj):
        return pd.DataFrame(columns=["id", "role", "class"]).set_index("id")
    cols = {"role": "first", "type": "first"}
    if "vclass" in traj:
        cols["vclass"] = "first"
    out = traj.groupby("id", sort=False).agg(cols).rename(columns={"type": "class"})
    return out


def control_share(traj: pd.DataFrame, since: float) -> tuple[float | None, pd.Series]:
    """Fraction of CAV vehicle-steps (``t >= since``) under control, and per CAV.

    Under control = ``controlled == 1`` (own network) or a command applied (``applied``
    not empty, generated road). None without CAV steps."""
    if traj is None or not len(traj) or "role" not in traj:
        return None, pd.Series(dtype=float)
    cav = traj[(traj["role"] == "cav") & (traj["t"] >= since - 1e-9)]
    if not len(cav):
        return None, pd.Series(dtype=float)
    if "controlled" in cav:
        on = cav["controlled"].astype(float) > 0
    else:
        on = cav["applied"].notna() if "applied" in cav else pd.Series(False, index=cav.index)
    per = on.groupby(cav["id"]).mean()
    return float(on.mean()), per


def _mean(s: pd.Series) -> float | None:
    s = pd.to_numeric(s, errors="coerce").dropna()
    return float(s.mean()) if len(s) else None


def _ratio(num: float, den: float) -> float | None:
    return float(num / den) if den and math.isfinite(num) and math.isfinite(den) and den > 0 else None


def group_summary(v: pd.DataFrame) -> dict[str, Any]:
    """Totals of a set of vehicles (rows of network_vehicles.csv); see docs/OUTPUTS.md."""
    fin = v[v["finished"] == 1]
    km = float(np.nansum(v["route_length_m"])) / 1e3
    hours = float(np.nansum(v["travel_time_s"])) / 3600.0
    fuel_g = float(np.nansum(v["fuel_mg"])) / 1e3
    return {
        "vehicles": len(v),
        "finished": len(fin),
        "travel_time_mean_s": _mean(fin["travel_time_s"]),
        "delay_mean_s": _mean(fin["time_loss_s"]),
        "stops_mean": _mean(v["stops"]),
        "vkt_km": km,
        "delay_s_per_km": _ratio(float(np.nansum(v["time_loss_s"])), km),
        "stops_per_km": _ratio(float(np.nansum(v["stops"])), km),
        "trip_speed_m_s": _ratio(km * 1e3, hours * 3600.0),
        "fuel_g_per_vkm": _ratio(fuel_g, km),
        "fuel_l_per_100km": _ratio(fuel_g / FUEL_DENSITY_G_PER_L * 100.0, km),
        "co2_g_per_vkm": _ratio(float(np.nansum(v["co2_mg"])) / 1e3, km),
    }


def vehicle_table(trip: pd.DataFrame, traj: pd.DataFrame, since: float) -> pd.DataFrame:
    """tripinfo rows joined with role and class from the trajectories, per-vehicle ratios."""
    v = trip.join(_roles(traj), on="id")
    v["role"] = v["role"].fillna("unknown")
    v["class"] = v["class"].fillna("unknown")
    km = v["route_length_m"] / 1e3
    v["fuel_g_per_km"] = (v["fuel_mg"] / 1e3 / km).where(km > 0)
    v["co2_g_per_km"] = (v["co2_mg"] / 1e3 / km).where(km > 0)
    _, per = control_share(traj, since)
    v["control_share"] = v["id"].map(per)
    return v


def _groups(v: pd.DataFrame, col: str) -> dict[str, Any]:
    if col not in v:
        return {}
    return {str(k): group_summary(g) for k, g in v.groupby(col, sort=True)}


def edge_table(series: pd.DataFrame, since: float) -> pd.DataFrame:
    """Per edge over the intervals that begin at or after ``since`` (see BY_DURATION,
    BY_SAMPLED); ``traveltime_s`` = the edge length (SUMO's traveltime x speed of an
    interval) / the window's speed; ``begin``, ``end`` the window [s]."""
    win = series[series["begin"] >= since - 1e-6] if len(series) else series
    if not len(win):
        return read_edgedata_empty()
    rows = []
    for edge, g in win.groupby("edge", sort=False):
        ws, wd = g["sampled_s"].fillna(0), (g["end"] - g["begin"]).clip(lower=0)
        row: dict[str, Any] = {"begin": g["begin"].min(), "end": g["end"].max(), "edge": edge}
        for col in EDGE_FIELDS.values():
            if col in BY_DURATION:
                row[col] = float(np.average(g[col].fillna(0), weights=wd)) if wd.sum() > 0 else math.nan
            elif col in BY_SAMPLED:
                ok = g[col].notna() & (ws > 0)
                row[col] = float(np.average(g.loc[ok, col], weights=ws[ok])) if ok.any() else math.nan
            elif col != "traveltime_s":
                row[col] = float(g[col].sum())
        length = (g["traveltime_s"] * g["speed_m_s"]).dropna()
        row["traveltime_s"] = (
            float(length.median()) / row["speed_m_s"]
            if len(length) and row["speed_m_s"] and row["speed_m_s"] > 0
            else math.nan
        )
        rows.append(row)
    return pd.DataFrame(rows, columns=["begin", "end", "edge", *EDGE_FIELDS.values()])


def summarise(folder: Path, traj: pd.DataFrame, since: float, end: float) -> dict[str, Any]:
    """All network metrics of the run folder (see module doc); tables under ``_tables``."""
    folder = Path(folder)
    tripfile = folder / (config_tripinfo(folder) or TRIPINFO)
    notes: list[str] = []
    trip, ok = read_tripinfo(tripfile) if tripfile.is_file() else (read_tripinfo_empty(), False)
    if not tripfile.is_file():
        notes.append(f"no tripinfo output ({tripfile.name})")
    elif not ok:
        notes.append(f"{tripfile.name} is truncated: vehicles after the break are missing")
    veh = vehicle_table(trip, traj, since)
    counted = veh[veh["role"] != "head"]
    series, ok_t = read_edgedata(folder / EDGEDATA) if (folder / EDGEDATA).is_file() else (read_edgedata_empty(), True)
    if not (folder / EDGEDATA).is_file():
        notes.append(f"no edgeData output ({EDGEDATA})")
    elif not ok_t:
        notes.append(f"{EDGEDATA} is truncated: intervals after the break are missing")
    edges = edge_table(series, since)
    share, _ = control_share(traj, since)
    in_window = counted[counted["depart"] >= since - 1e-9] if since > 0 else counted
    arrivals = counted["arrival"].dropna()
    span_h = (end - since) / 3600.0
    totals = group_summary(in_window)
    totals.update(
        {
            "arrived": int((arrivals >= since - 1e-9).sum()),
            "throughput_veh_h": _ratio(float((arrivals >= since - 1e-9).sum()), span_h),
            "cav_control_share": share,
        }
    )
    return {
        "since_s": float(since),
        "end_s": float(end),
        "tripinfo": tripfile.name,
        "edge_period_s": float((series["end"] - series["begin"]).median()) if len(series) else None,
        "totals": totals,
        "by_role": _groups(in_window, "role"),
        "by_class": _groups(in_window, "class"),
        "by_vtype": _groups(in_window, "vtype"),
        "edges": {
            "n": len(edges),
            "speed_mean_m_s": _wmean(edges, "speed_m_s"),
            "density_mean_veh_km": _wmean(edges, "density_veh_km"),
            "flow_mean_veh_h": _wmean(edges, "flow_veh_h"),
        },
        "notes": notes,
        "_tables": {"network_vehicles.csv": veh, "network_edges.csv": edges, "network_edges_t.csv": series},
    }


def _wmean(edges: pd.DataFrame, col: str) -> float | None:
    if not len(edges) or edges["sampled_s"].sum() <= 0:
        return None
    ok = edges[col].notna()
    return float(np.average(edges.loc[ok, col], weights=edges.loc[ok, "sampled_s"])) if ok.any() else None


#: network_metrics.json totals copied into metrics.json as ``net_<key>``
HEADLINE = (
    "vehicles",
    "finished",
    "arrived",
    "throughput_veh_h",
    "travel_time_mean_s",
    "delay_mean_s",
    "delay_s_per_km",
    "stops_mean",
    "stops_per_km",
    "trip_speed_m_s",
    "vkt_km",
    "fuel_g_per_vkm",
    "fuel_l_per_100km",
    "co2_g_per_vkm",
    "cav_control_share",
)


def headline(summary: dict[str, Any]) -> dict[str, Any]:
    """The ``net_*`` keys for metrics.json."""
    t = summary["totals"]
    out = {f"net_{k}": t.get(k) for k in HEADLINE}
    out["net_edge_speed_mean_m_s"] = summary["edges"]["speed_mean_m_s"]
    return out


def write_network_metrics(folder: Path, traj: pd.DataFrame, since: float, end: float) -> dict[str, Any]:
    """Write network_metrics.json and the CSVs into ``folder``; return :func:`headline`.

    Never raises for missing or broken SUMO outputs: what is missing is ``null`` and
    named in ``notes``."""
    folder = Path(folder)
    s = summarise(folder, traj, since, end)
    for name, df in s.pop("_tables").items():
        tmp = folder / f".{name}.tmp"
        df.to_csv(tmp, index=False, float_format="%.6g")
        os.replace(tmp, folder / name)
    tmp = folder / ".network_metrics.json.tmp"
    tmp.write_text(json.dumps(_finite(s), indent=2, allow_nan=False, default=_json_default))
    os.replace(tmp, folder / "network_metrics.json")
    return _finite(headline(s))


def _finite(o: Any) -> Any:
    """Non-finite floats -> None, recursively (JSON has no NaN)."""
    if isinstance(o, dict):
        return {k: _finite(v) for k, v in o.items()}
    if isinstance(o, (list, tuple)):
        return [_finite(v) for v in o]
    if isinstance(o, (float, np.floating)):
        return float(o) if math.isfinite(o) else None
    return o


def _json_default(o: Any) -> Any:
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o) if math.isfinite(o) else None
    return str(o)
