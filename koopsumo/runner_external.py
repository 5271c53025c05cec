"""One run on your own SUMO scenario (``sumo:`` section): the loop, outputs, metrics.

Each step: :meth:`KoopsumoController.observe` finds the local systems (one per CAV
with a leader, merged where CAVs are within range of each other), ``act`` calls the
controller once per system and the safety filter, ``apply`` commands / releases the
CAVs, SUMO steps. Outputs (docs/OUTPUTS.md) are staged and moved into place as in
:mod:`koopsumo.runner`; an interrupted run writes what it has with ``partial: true``.
"""
from __future__ import annotations

import json
import logging
import os
import shutil
import signal
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import yaml
from tqdm import tqdm

from koopsumo.api import KoopsumoController
from koopsumo.config import Scenario, resolved_dict
from koopsumo.metrics import timing_summary, trajectory_metrics
from koopsumo.netmetrics import write_network_metrics  # netm hook
from koopsumo.sim.external import ExternalSession, prepare_run_files

log = logging.getLogger("koopsumo")
FUEL_DENSITY_G_PER_L = 745.0


class ExternalRecorder:
    """Rows per step for the vehicles present (their number changes as they come and go)."""

    def __init__(self) -> None:
        self.cols: dict[str, list[np.ndarray]] = {}
        self.stats: list[dict[str, Any]] = []
        self.systems: list[dict[str, Any]] = []
        self.k = 0

    def log(self, kc: KoopsumoController, systems: list, applied: dict[str, float], extras: dict,
            sumo_ms: float, n_controlled: int) -> None:
        st = kc.state
        n = len(st.ids)
        sys_key = np.full(n, "", dtype=object)
        sys_role = np.full(n, "", dtype=object)
        for s in systems:
            for pos, i in enumerate(s.members):
                if pos == 0:
                    if not sys_key[i]:  # a head that also belongs to the system ahead keeps that one
                        sys_role[i] = "head"
                        sys_key[i] = s.key
                    continue
                sys_key[i] = s.key
                sys_role[i] = "cav" if s.obs.is_cav[pos] else "hdv"
        lead = st.leader
        info = kc.reader.info
        ids = np.array(st.ids + [""], dtype=object)
        cols = {
            "t": np.full(n, round(st.t, 6)), "id": st.ids,
            "role": np.where(st.is_cav, "cav", "hdv"),
            "type": [info[v].model_class for v in st.ids], "vtype": [info[v].sumo_type for v in st.ids],
            "vclass": [info[v].vclass for v in st.ids], "lane": st.lane, "pos": st.lane_pos,
            "x": extras["x"], "y": extras["y"], "speed": st.speed, "accel": st.accel, "gap": st.gap,
            "leader": ids[np.where(lead >= 0, lead, n)],
            "leader_speed": np.where(lead >= 0, st.speed[np.maximum(lead, 0)], np.nan),
            "system": sys_key, "system_role": sys_role,
            "controlled": np.array([v in applied for v in st.ids], dtype=np.int8),
            "command": np.array([kc.last_raw.get(v, np.nan) for v in st.ids], dtype=float),
            "applied": np.array([applied.get(v, np.nan) for v in st.ids], dtype=float),
            "fuel_mg_s": extras["fuel_mg_s"], "co2_mg_s": extras["co2_mg_s"],
        }
        for key, val in cols.items():
            self.cols.setdefault(key, []).append(np.asarray(val))
        stats = kc.stats()
        self.stats.append({"t": st.t, **{k: float(stats.get(k, 0.0)) for k in
                                         ("encode_ms", "assemble_ms", "solve_ms", "total_ms")},
                           "act_ms": float(stats.get("act_ms", 0.0)), "sumo_ms": sumo_ms,
                           "solver_failed": int(stats.get("solver_failed", 0)),
                           "slack_active": int(stats.get("slack_active", 0)),
                           "fallback": int(stats.get("fallback", 0)),
                           "safety_interventions": int(stats.get("safety_interventions", 0)),
                           "n_systems": len(systems), "n_vehicles": n})
        sizes = [len(s.members) - 1 for s in systems]
        self.systems.append({
            "t": st.t, "n_vehicles": n, "n_cav": int(st.is_cav.sum()),
            "n_cav_eligible": int(st.eligible.sum()), "n_systems": len(systems),
            "n_in_systems": int(sum(sizes)), "n_cav_in_systems": int(sum(int(s.obs.is_cav.sum()) for s in systems)),
            "n_multi_cav_systems": int(sum(int(s.obs.is_cav.sum()) > 1 for s in systems)),
            "mean_system_size": float(np.mean(sizes)) if sizes else 0.0, "n_controlled": n_controlled,
            "formed": kc.formed_now, "dissolved": kc.dissolved_now})
        self.k += 1

    def trajectories(self) -> pd.DataFrame:
        if not self.cols:
            return pd.DataFrame(columns=["t", "id", "role", "type", "speed", "accel", "gap", "leader_speed",
                                         "fuel_mg_s", "co2_mg_s"])
        return pd.DataFrame({k: np.concatenate(v) for k, v in self.cols.items()})


class _Terminated(Exception):
    pass


def _on_sigterm(signum: int, frame: Any) -> None:
    raise _Terminated("terminated by signal")


def run_external(sc: Scenario, out_dir: Path, progress: bool | None = None, gui: bool = False) -> dict[str, Any]:
    """Run ``sc`` (with ``sc.sumo``) into ``out_dir``; return metrics.json's content."""
    from koopsumo.runner import _main_thread, _move_into_place, atomic_write_text

    kc = KoopsumoController(sc)  # ConfigError (controller params, model) before anything is written
    stage = out_dir.parent / f".{out_dir.name}.partial"
    if stage.exists():
        shutil.rmtree(stage)
    stage.mkdir(parents=True)
    try:
        files = prepare_run_files(sc, stage)
    except Exception:
        shutil.rmtree(stage, ignore_errors=True)
        raise
    for w in files.warnings:
        log.warning("warning: %s", w)
    rec = ExternalRecorder()
    sim = ExternalSession(sc, files, fcd_path=stage / "fcd.xml" if sc.outputs.fcd else None, gui=gui)
    wall0, error = time.perf_counter(), None
    old = signal.signal(signal.SIGTERM, _on_sigterm) if _main_thread() else None
    try:
        with sim:
            bar = tqdm(total=sim.n_steps, desc=f"{sc.name} [{sc.controller.type}]", unit="step",
                       disable=(not progress) if progress is not None else None, leave=False)
            for _ in range(sim.n_steps):
                systems = kc.observe(sim.traci)
                t0 = time.perf_counter()
                applied = kc.act(systems)
                kc.last_stats["act_ms"] = (time.perf_counter() - t0) * 1e3
                kc.apply(sim.traci, applied)
                extras = sim.extras(kc.state.ids)
                t1 = time.perf_counter()
                sim.step()
                rec.log(kc, systems, applied, extras, (time.perf_counter() - t1) * 1e3, len(kc.controlled))
                bar.update(1)
                if sim.finished():
                    break
            bar.close()
    except (_Terminated, KeyboardInterrupt) as exc:
        error = f"interrupted: {exc or type(exc).__name__}"
    except Exception as exc:  # SUMO or controller failure mid-run: keep what we have
        if rec.k == 0:
            shutil.rmtree(stage, ignore_errors=True)
            raise
        error = f"{type(exc).__name__}: {str(exc).strip().splitlines()[0] if str(exc).strip() else ''}"
    finally:
        if old is not None:
            signal.signal(signal.SIGTERM, old)
    m = _write_outputs(sc, stage, rec, sim, kc, files, time.perf_counter() - wall0, error, atomic_write_text)
    for w in kc.warnings():
        log.warning("warning: %s", w)
    _move_into_place(stage, out_dir)
    m["out_dir"] = str(out_dir)
    return m


def _write_outputs(sc: Scenario, stage: Path, rec: ExternalRecorder, sim: ExternalSession,
                   kc: KoopsumoController, files: Any, wall: float, error: str | None, write: Any) -> dict:
    traj = rec.trajectories()
    timings = pd.DataFrame(rec.stats)
    sysdf = pd.DataFrame(rec.systems)
    t_from = files.begin + sc.sumo.warmup
    m = trajectory_metrics(traj, t_from)
    after = traj[traj["t"] >= t_from - 1e-9]
    per = after.groupby("id")["speed"].std(ddof=0)
    summ = kc.summary()
    m.update({
        "v_std_mean_per_vehicle": float(per.mean()) if len(per) else None,
        "accel_std": float(after["accel"].std(ddof=0)) if len(after) else None,
        "collisions": int(sim.collisions), "teleports": int(sim.teleports),
        "emergency_stops_sumo": int(sim.emergency_stops),
        "safety_interventions": int(kc.safety.interventions),
        "safety_nonfinite_commands": int(kc.safety.nonfinite),
        "solver_failures": summ.pop("solver_failures"),
        "fuel_l": float(np.nansum(traj["fuel_mg_s"]) * sc.dt / 1e3 / FUEL_DENSITY_G_PER_L) if len(traj) else 0.0,
        "co2_g": float(np.nansum(traj["co2_mg_s"]) * sc.dt / 1e3) if len(traj) else 0.0,
        "controller_ms": timing_summary(timings) if len(timings) else timing_summary(pd.DataFrame()),
        "n_systems_max": int(sysdf["n_systems"].max()) if len(sysdf) else 0,
        "n_systems_mean": float(sysdf["n_systems"].mean()) if len(sysdf) else 0.0,
        "mean_system_size": float(sysdf.loc[sysdf["n_systems"] > 0, "mean_system_size"].mean())
        if len(sysdf) and (sysdf["n_systems"] > 0).any() else 0.0,
        **summ,
        "warnings": files.warnings + kc.warnings(),
        "events": sim.events[:1000], "n_events": len(sim.events),
        "partial": error is not None, "error": error, "controller": sc.controller.type,
        "source": "sumo", "sumocfg": "run.sumocfg", "begin_s": files.begin, "metrics_from_s": t_from,
        "n_vehicles": int(traj["id"].nunique()) if len(traj) else 0,
        "n_cav": int(traj.loc[traj["role"] == "cav", "id"].nunique()) if len(traj) else 0,
        "departed": int(sim.departed), "arrived": int(sim.arrived),
        "duration_s": float(traj["t"].max() - files.begin) if len(traj) else 0.0,
        "steps": int(rec.k), "wall_s": wall,
        "real_time_factor": (rec.k * sc.dt) / wall if wall > 0 else None,
        "sumo_ms_median": float(np.median(timings["sumo_ms"])) if len(timings) else None,
    })
    if len(timings):
        m["slack_active_steps"] = int((timings["slack_active"] > 0).sum())
    traj.to_csv(stage / ".trajectories.csv.tmp", index=False, float_format="%.6g")
    os.replace(stage / ".trajectories.csv.tmp", stage / "trajectories.csv")
    if sc.outputs.parquet and len(traj):
        try:
            traj.to_parquet(stage / ".trajectories.parquet.tmp", index=False)
            os.replace(stage / ".trajectories.parquet.tmp", stage / "trajectories.parquet")
        except ImportError:
            pass  # pyarrow absent: CSV only
    timings.to_csv(stage / "timings.csv", index=False, float_format="%.6g")
    sysdf.to_csv(stage / "systems.csv", index=False, float_format="%.6g")
    resolved = resolved_dict(sc)
    resolved["duration"] = files.duration
    write(stage / "scenario.resolved.yaml", yaml.safe_dump(resolved, sort_keys=False))
    if sc.outputs.plots and len(sysdf):
        systems_plot(sysdf, stage / "systems.png", f"{sc.name} — controller {sc.controller.type}")
    m.update(write_network_metrics(stage, traj, t_from, float(traj["t"].max()) if len(traj) else t_from))  # netm hook
    write(stage / "metrics.json", json.dumps(m, indent=2, default=_json_default))
    return m


def systems_plot(sysdf: pd.DataFrame, path: Path, title: str = "") -> None:
    """Local systems over time: count, CAVs controlled, cumulative formed/dissolved."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(2, 1, figsize=(9, 6), sharex=True)
    t = sysdf["t"]
    axes[0].step(t, sysdf["n_systems"], where="post", label="local systems", lw=1.6)
    axes[0].step(t, sysdf["n_multi_cav_systems"], where="post", label="with >1 CAV", lw=1.0)
    axes[0].step(t, sysdf["n_cav"], where="post", label="CAVs in network", lw=0.9, ls=":")
    axes[0].step(t, sysdf["n_controlled"], where="post", label="CAVs controlled", lw=1.0, ls="--")
    axes[0].set_ylabel("count [-]")
    axes[0].legend(fontsize=8, loc="upper left")
    axes[1].plot(t, sysdf["formed"].cumsum(), label="formed (cumulative)")
    axes[1].plot(t, sysdf["dissolved"].cumsum(), label="dissolved (cumulative)")
    axes[1].set_ylabel("systems [-]")
    axes[1].set_xlabel("time [s]")
    axes[1].legend(fontsize=8, loc="upper left")
    axes[0].set_title(title or "local systems")
    for ax in axes:
        ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def _json_default(o: Any) -> Any:
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)
