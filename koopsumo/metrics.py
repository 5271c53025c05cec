"""Oscillation and safety metrics of one run (names fixed by docs/DESIGN.md).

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


def trajectory_metrics(traj: pd.DataFrame, t_disturbance: float = 0.0) -> dict[str, Any]:
    """Metrics from a trajectories table (columns t, id, role, speed, accel, gap, leader_speed).

    Samples at ``t >= t_disturbance`` (within 1 ns) count for the standard deviations;
    the extremes (max |a|, min gap, min TTC) and the braking counts use the whole run.
    An empty table gives ``None`` for every value.
    """
    fol = traj[traj["role"] != "head"]
    after = fol[fol["t"] >= t_disturbance - 1e-9]
    out: dict[str, Any] = {}
    out["v_std"] = float(after["speed"].std(ddof=0)) if len(after) else None
    out["h_std"] = float(after["gap"].std(ddof=0)) if len(after) else None
    per = traj[traj["t"] >= t_disturbance - 1e-9].groupby("id")["speed"].std(ddof=0)
    order = list(traj.drop_duplicates("id")["id"])
    out["v_std_per_vehicle"] = [float(per[i]) if i in per.index else math.nan for i in order]
    out["vehicle_order"] = order
    out["max_abs_accel"] = float(fol["accel"].abs().max()) if len(fol) else None
    out["min_gap"] = float(fol["gap"].min()) if len(fol) else None
    closing = fol["speed"] - fol["leader_speed"]
    mask = closing > 1e-6
    ttc = float((fol["gap"][mask] / closing[mask]).min())  # NaN when nobody closes in
    out["min_ttc"] = ttc if math.isfinite(ttc) else None
    out["mean_speed"] = float(fol["speed"].mean()) if len(fol) else None
    out.update(braking_onsets(fol))
    return out


def braking_onsets(fol: pd.DataFrame) -> dict[str, int]:
    """Onsets of emergency and hard braking per vehicle: a step at or past the limit whose
    previous step (of the same vehicle) was not one. Keys ``emergency_brakes``,
    ``hard_brakes`` and their ``_cav`` counts."""
    f2 = fol.sort_values(["id", "t"])
    ids = f2["id"].to_numpy()
    is_cav = f2["role"].to_numpy() == "cav"
    out = {}
    for name, limit in (("emergency_brakes", EMERGENCY_DECEL), ("hard_brakes", HARD_DECEL)):
        braking = (f2["accel"] <= -limit + 1e-9).to_numpy()
        continued = np.zeros(len(braking), dtype=bool)
        continued[1:] = braking[:-1] & (ids[1:] == ids[:-1])
        onset = braking & ~continued
        out[name] = int(onset.sum())
        out[f"{name}_cav"] = int((onset & is_cav).sum())
    return out


def timing_summary(timings: pd.DataFrame) -> dict[str, dict[str, float]]:
    """``{encode, assemble, solve, total}`` each ``{median, p99}`` in ms; non-finite
    values are ignored, a missing or empty column gives zeros."""
    res = {}
    for key in ("encode", "assemble", "solve", "total"):
        col = f"{key}_ms"
        vals = timings[col].to_numpy(dtype=float) if col in timings else np.empty(0)
        vals = vals[np.isfinite(vals)]
        if len(vals):
            res[key] = {"median": float(np.median(vals)), "p99": float(np.percentile(vals, 99))}
        else:
            res[key] = {"median": 0.0, "p99": 0.0}
    return res
