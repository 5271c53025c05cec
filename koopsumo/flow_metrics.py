"""Flow metrics over every vehicle after the warm-up (docs/OUTPUTS.md, *flow metrics*).

The wave-damping figures of a run, from the trajectories table alone (so they work for
vehicles that never arrive, as on a ring road, where SUMO's tripinfo has nothing):

- ``flow_v_std`` [m/s]: pooled speed standard deviation over every vehicle but a
  scripted head and every step with ``t >= since``; ``flow_v_std_vehicle`` the mean of
  the per-vehicle speed standard deviations over the same samples;
- ``flow_mean_speed`` [m/s]: mean speed over those samples;
- ``flow_fuel_g_per_vkm`` [g/km]: fuel burnt over distance driven, both summed over those
  samples (``sum fuel_mg_s / sum speed``: mg per m = g per km), every vehicle counted
  whether it arrives or not;
- ``flow_h_std_hdv`` [m]: pooled gap standard deviation of the HDVs only (a CAV's own gap
  is its buffer and may swing);
- ``cav_decel_onsets`` / ``cav_decel_threshold`` [m/s^2]: how many times a CAV started a
  deceleration of at least the threshold (``outputs.decel_threshold``, default 3), and
  ``cav_min_accel`` [m/s^2] the hardest CAV deceleration after ``since``.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

__all__ = ["flow_metrics"]


def _onsets(rows: pd.DataFrame, limit: float) -> int:
    """Steps at or past ``-limit`` whose previous sample of the same vehicle was not."""
    r = rows.sort_values(["id", "t"])
    ids = r["id"].to_numpy()
    braking = r["accel"].to_numpy(dtype=float) <= -limit + 1e-9
    continued = np.zeros(len(braking), dtype=bool)
    continued[1:] = braking[:-1] & (ids[1:] == ids[:-1])
    return int((braking & ~continued).sum())


def flow_metrics(traj: pd.DataFrame, since: float, decel_threshold: float = 3.0) -> dict[str, Any]:
    """The module's metrics of a trajectories table (columns t, id, role, speed, accel,
    gap, fuel_mg_s); ``None`` where no sample counts."""
    out: dict[str, Any] = {"cav_decel_threshold": float(decel_threshold)}
    keys = (
        "flow_v_std",
        "flow_v_std_vehicle",
        "flow_mean_speed",
        "flow_fuel_g_per_vkm",
        "flow_h_std_hdv",
        "cav_min_accel",
    )
    out.update(dict.fromkeys(keys))
    out["cav_decel_onsets"] = 0
    if not len(traj):
        return out
    rows = traj[(traj["role"] != "head") & (traj["t"] >= since - 1e-9)]
    if not len(rows):
        return out
    speed = rows["speed"].to_numpy(dtype=float)
    out["flow_v_std"] = float(np.std(speed))
    out["flow_v_std_vehicle"] = float(rows.groupby("id")["speed"].std(ddof=0).mean())
    out["flow_mean_speed"] = float(np.mean(speed))
    dist = float(np.nansum(speed))
    if "fuel_mg_s" in rows and dist > 0:
        out["flow_fuel_g_per_vkm"] = float(np.nansum(rows["fuel_mg_s"].to_numpy(dtype=float)) / dist)
    hdv_gap = rows.loc[rows["role"] == "hdv", "gap"].to_numpy(dtype=float)
    hdv_gap = hdv_gap[np.isfinite(hdv_gap)]
    if len(hdv_gap):
        out["flow_h_std_hdv"] = float(np.std(hdv_gap))
    cav = rows[rows["role"] == "cav"]
    if len(cav):
        out["cav_min_accel"] = float(cav["accel"].min())
        out["cav_decel_onsets"] = _onsets(cav, decel_threshold)
    return out
