"""metrics.json and the files of one run, the same for both traffic sources.

The run's recorder (:mod:`koopsumo.runtime.records`) adds what depends on the kind of
traffic source (its ``metrics``, ``summary``, tables and plots); the rest is here:
safety, fuel / CO2, controller timings, events, the run's status (``partial``,
``error``, ``interrupted_by``), ``steps`` (the number of rows of timings.csv), wall time.
File writing goes through :mod:`koopsumo.runtime.outputs`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml

from koopsumo.config import resolved_dict
from koopsumo.flow_metrics import flow_metrics
from koopsumo.metrics import timing_summary
from koopsumo.netmetrics import write_network_metrics
from koopsumo.runtime.outputs import FUEL_DENSITY_G_PER_L, atomic_write_text, write_extras, write_json, write_table
from koopsumo.runtime.records import RunRecorder


def run_metrics(
    sc: Any,
    source: Any,
    rec: RunRecorder,
    traj: pd.DataFrame,
    timings: pd.DataFrame,
    wall: float,
    error: str | None,
    signal_name: str | None,
) -> dict[str, Any]:
    """metrics.json's content (docs/DESIGN.md names; more keys freely)."""
    sim, safety = source.sim, source.pool.safety
    m = rec.metrics(traj, timings)
    counted = traj[rec.fuel_rows(traj)] if len(traj) else traj
    steps = len(timings)
    m.update(
        {
            "collisions": int(sim.collisions),
            "teleports": int(sim.teleports),
            "safety_interventions": int(safety.interventions),
            "safety_nonfinite_commands": int(safety.nonfinite),
            "fuel_l": float(np.nansum(counted["fuel_mg_s"]) * sc.dt / 1e3 / FUEL_DENSITY_G_PER_L) if len(traj) else 0.0,
            "co2_g": float(np.nansum(counted["co2_mg_s"]) * sc.dt / 1e3) if len(traj) else 0.0,
            "controller_ms": timing_summary(timings),
            "events": sim.events[:1000],
            "n_events": len(sim.events),
            "partial": error is not None,
            "error": error,
            "interrupted_by": signal_name,
            "controller": sc.controller.type,
            "steps": steps,
            "wall_s": wall,
            "real_time_factor": (steps * sc.dt) / wall if wall > 0 else None,
            "sumo_ms_median": float(np.median(timings["sumo_ms"])) if steps else None,
        }
    )
    if steps and "slack_active" in timings:
        m["slack_active_steps"] = int((timings["slack_active"].astype(float) > 0).sum())
    since = m["metrics_from_s"] if "metrics_from_s" in m else float(getattr(sc.head, "t_start", 0.0))
    m.update(flow_metrics(traj, float(since or 0.0), sc.outputs.decel_threshold))
    m.update(safety.summary())  # interventions by kind
    m.update(rec.summary())
    return m


def write_run(
    stage: Path, sc: Any, source: Any, rec: RunRecorder, traj: pd.DataFrame, timings: pd.DataFrame, m: dict[str, Any]
) -> None:
    """Every output file of the run into ``stage``; metrics.json (with the extra
    writers' keys) last."""
    write_table(traj, stage / "trajectories.csv")
    if sc.outputs.parquet and len(traj):
        try:
            write_table(traj, stage / "trajectories.parquet")
        except ImportError:
            pass  # pyarrow absent: CSV only
    write_table(timings, stage / "timings.csv")
    rec.write_tables(stage, sc.outputs.plots, traj)
    resolved = resolved_dict(sc)
    if rec.resolved_duration() is not None:
        resolved["duration"] = rec.resolved_duration()
    atomic_write_text(stage / "scenario.resolved.yaml", yaml.safe_dump(resolved, sort_keys=False))
    end = float(traj["t"].max()) if len(traj) else 0.0
    m.update(write_network_metrics(stage, traj, float(m.get("metrics_from_s") or 0.0), end))
    m.update(write_extras(stage, sc, source.sim))
    write_json(stage / "metrics.json", m)
