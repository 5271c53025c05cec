"""Oscillation and safety metrics of one run (names fixed by DESIGN.md).

All metrics are computed from the trajectories table, so anyone can recompute them
from ``trajectories.csv``:

- ``v_std``, ``h_std``: pooled standard deviation of speed [m/s] and gap [m] over all
  followers (head excluded) and all steps with ``t >= t_disturbance`` (paper Table 5).
- ``v_std_per_vehicle``: per-vehicle speed std over the same steps, head first
  (amplification along the platoon).
- ``max_abs_accel`` [m/s^2], ``min_gap`` [m], ``min_ttc`` [s] (over followers, whole run;
  TTC only where the follower is closing in), ``mean_speed`` [m/s].
- ``emergency_brakes``: onsets of a deceleration of at least ``EMERGENCY_DECEL`` = 9 m/s^2
  by a follower, SUMO's own definition (its emergencyDecel, which SUMO reports as
  emergency braking); ``emergency_brakes_cav`` counts those of CAVs.
- ``hard_brakes`` / ``hard_brakes_cav``: onsets of a deceleration of at least
  ``HARD_DECEL`` = 6 m/s^2 (beyond the IDM's comfortable 4 and the MPC's bound of 6).
"""
from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd

#: deceleration that counts as emergency braking [m/s^2]: SUMO's emergencyDecel (the
#: vTypes keep its default 9), at which SUMO itself reports emergency braking
EMERGENCY_DECEL = 9.0
#: deceleration that counts as hard braking [m/s^2]: beyond the MPC's bound
HARD_DECEL = 6.0


def _finite_or_none(x: float) -> float | None:
    return float(x) if x is not None and math.isfinite(x) else None


def trajectory_metrics(traj: pd.DataFrame, t_disturbance: float = 0.0) -> dict[str, Any]:
    """Metrics from a trajectories table (columns t, id, role, speed, accel, gap, leader_speed)."""
    fol = traj[traj["role"] != "head"]
    after = fol[fol["t"] >= t_disturbance - 1e-9]
    out: dict[str, Any] = {}
    out["v_std"] = float(after["speed"].std(ddof=0)) if len(after) else None
    out["h_std"] = float(after["gap"].std(ddof=0)) if len(after) else None
    per = traj[traj["t"] >= t_disturbance - 1e-9].groupby("id", sort=False)["speed"].std(ddof=0)
    order = traj.drop_duplicates("id")[["id"]]
    out["v_std_per_vehicle"] = [float(per.get(i, float("nan"))) for i in order["id"]]
    out["vehicle_order"] = list(order["id"])
    out["max_abs_accel"] = float(fol["accel"].abs().max()) if len(fol) else None
    out["min_gap"] = float(fol["gap"].min()) if len(fol) else None
    closing = fol["speed"] - fol["leader_speed"]
    mask = closing > 1e-6
    ttc = (fol["gap"][mask] / closing[mask]).min() if mask.any() else math.inf
    out["min_ttc"] = _finite_or_none(ttc)
    out["mean_speed"] = float(fol["speed"].mean()) if len(fol) else None
    f2 = fol.sort_values(["id", "t"], kind="stable")
    same = np.r_[False, f2["id"].to_numpy()[1:] == f2["id"].to_numpy()[:-1]]
    is_cav = f2["role"].to_numpy() == "cav"
    for name, limit in (("emergency_brakes", EMERGENCY_DECEL), ("hard_brakes", HARD_DECEL)):
        # onsets per vehicle: a braking step past the limit whose previous step was not one
        h2 = (f2["accel"] <= -limit + 1e-9).to_numpy()
        onset = h2 & ~(np.r_[False, h2[:-1]] & same)
        out[name] = int(onset.sum())
        out[f"{name}_cav"] = int((onset & is_cav).sum())
    return out


def timing_summary(timings: pd.DataFrame) -> dict[str, dict[str, float]]:
    """``{encode, assemble, solve, total}`` each ``{median, p99}`` in ms."""
    res = {}
    for key in ("encode", "assemble", "solve", "total"):
        col = f"{key}_ms"
        vals = timings[col].to_numpy(float) if col in timings else np.zeros(1)
        vals = vals[np.isfinite(vals)] if len(vals) else np.zeros(1)
        if len(vals) == 0:
            vals = np.zeros(1)
        res[key] = {"median": float(np.median(vals)), "p99": float(np.percentile(vals, 99))}
    return res
