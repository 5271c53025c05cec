"""One co-simulation run: controller + safety filter in the libsumo loop, outputs.

Outputs go to a staging folder ``.<name>.partial`` beside the output folder and are
moved into place as a whole when the run ends, so a killed run never leaves a folder
that looks complete. A run that ends early (SUMO error, Ctrl-C, SIGTERM) still writes
what it has, with ``"partial": true`` in metrics.json.
"""
from __future__ import annotations

import json
import os
import shutil
import signal
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml
from tqdm import tqdm

from koopsumo.config import Scenario, resolved_dict
from koopsumo.control.base import make_controller
from koopsumo.control.safety import SafetyFilter
from koopsumo.metrics import timing_summary, trajectory_metrics
from koopsumo.netmetrics import write_network_metrics  # netm hook
from koopsumo.sim.recorder import Recorder
from koopsumo.sim.network import HEAD_ID
from koopsumo.sim.session import SumoSession

#: gasoline density used to turn SUMO's fuel mass [mg] into litres
FUEL_DENSITY_G_PER_L = 745.0


def default_out_dir(sc: Scenario) -> Path:
    return Path(sc.outputs.dir) if sc.outputs.dir else Path("results") / sc.name


def atomic_write_text(path: Path, text: str) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    tmp.write_text(text)
    os.replace(tmp, path)


def disturbance_start(sc: Scenario) -> float:
    return float(getattr(sc.head, "t_start", 0.0))


class _Terminated(Exception):
    pass


class _EndedEarly(Exception):
    pass


def _on_sigterm(signum: int, frame: Any) -> None:
    raise _Terminated("terminated by signal")


class ControllerGuard:
    """Runs ``controller.act`` so that no fault of the controller stops the run.

    A non-finite observation (speed, gap or history of any vehicle), an exception in
    the controller, or a non-finite command makes every CAV's command ``nan`` for this
    step; the safety filter then applies its fallback (hold the current speed, capped by
    the safe speed). Each case is counted; the first message is kept for metrics.json.
    """

    def __init__(self, controller: Any) -> None:
        self.controller = controller
        self.counts = {"controller_errors": 0, "nonfinite_observations": 0, "nonfinite_commands": 0}
        self.first_error: str | None = None

    def act(self, obs: Any) -> tuple[dict[str, float], dict[str, Any]]:
        cavs = [vid for vid, c in zip(obs.ids, obs.is_cav) if c]
        fallback = {vid: float("nan") for vid in cavs}
        finite = (np.all(np.isfinite(obs.speed)) and np.all(np.isfinite(obs.gap[1:]))
                  and np.all(np.isfinite(obs.accel)) and np.all(np.isfinite(obs.history[1:])))
        if not finite:
            self.counts["nonfinite_observations"] += 1
            self._note(f"non-finite observation at t={obs.t:.2f} s")
            return fallback, {"fallback": 1}
        try:
            commands = dict(self.controller.act(obs))
            stats = dict(self.controller.stats())
        except Exception as exc:  # any controller fault: fall back, count, go on
            self.counts["controller_errors"] += 1
            self._note(f"t={obs.t:.2f} s: {type(exc).__name__}: {str(exc).splitlines()[0] if str(exc) else ''}")
            return fallback, {"fallback": 1}
        cav_set = set(cavs)
        commands = {vid: float(v) for vid, v in commands.items() if vid in cav_set}
        bad = [vid for vid, v in commands.items() if not np.isfinite(v)]
        if bad:
            self.counts["nonfinite_commands"] += 1
            self._note(f"non-finite command for {bad[0]} at t={obs.t:.2f} s")
            stats["fallback"] = 1
        return commands, stats

    def _note(self, msg: str) -> None:
        if self.first_error is None:
            self.first_error = msg

    def summary(self) -> dict[str, Any]:
        return {**self.counts, "controller_first_error": self.first_error}


def run_scenario(sc: Scenario, out_dir: Path | None = None, progress: bool | None = None,
                 gui: bool = False) -> dict[str, Any]:
    """Run ``sc``; write outputs into ``out_dir``; return metrics.json's content.

    Raises ConfigError before anything is written when the controller's parameters or
    files are wrong.
    """
    out_dir = Path(out_dir) if out_dir is not None else default_out_dir(sc)
    if sc.sumo is not None:  # your own SUMO network: local systems per lane (runner_external)
        from koopsumo.runner_external import run_external

        return run_external(sc, out_dir, progress=progress, gui=gui)
    controller = make_controller(sc.controller.type, dict(sc.controller.params), sc)
    drives = getattr(controller, "drives_cavs", True)
    stage = out_dir.parent / f".{out_dir.name}.partial"
    if stage.exists():
        shutil.rmtree(stage)
    stage.mkdir(parents=True)
    safety = SafetyFilter(**sc.safety.model_dump())
    wall0 = time.perf_counter()
    error: str | None = None
    old_handler = signal.signal(signal.SIGTERM, _on_sigterm) if _main_thread() else None
    guard = ControllerGuard(controller)
    sim = SumoSession(sc, stage, fcd_path=stage / "fcd.xml" if sc.outputs.fcd else None, gui=gui)
    rec: Recorder | None = None
    try:
        with sim:
            roles = ["head"] + [rv.role for rv in sim.platoon]
            rec = Recorder(sim.all_ids, roles, sim.vtype_all, sim.n_steps)
            obs = sim.observe()
            controller.reset(obs)
            if drives:
                sim.take_control()
            bar = tqdm(total=sim.n_steps, desc=f"{sc.name} [{sc.controller.type}]", unit="step",
                       disable=(not progress) if progress is not None else None, leave=False)
            for k in range(sim.n_steps):
                if k:
                    obs = sim.observe()
                if obs.ids[0] != HEAD_ID:
                    raise _EndedEarly(f"head vehicle left the simulation at t={obs.t:.2f} s")
                t0 = time.perf_counter()
                commands, stats = guard.act(obs) if drives else ({}, {})
                ctrl_ms = (time.perf_counter() - t0) * 1e3
                stats.setdefault("total_ms", ctrl_ms)
                stats["act_ms"] = ctrl_ms
                idx = {vid: i for i, vid in enumerate(obs.ids)}
                before = safety.interventions
                applied = safety.filter_many(commands, idx, obs.speed, obs.gap, sc.dt)
                stats["safety_interventions"] = safety.interventions - before
                sim.apply(applied)
                fuel, co2 = sim.fuel_co2(obs.ids)
                t1 = time.perf_counter()
                sim.step()
                sumo_ms = (time.perf_counter() - t1) * 1e3
                rec.log(obs, commands, applied, stats, sumo_ms, fuel, co2)
                bar.update(1)
                if sim.vehicles_left() == 0:
                    raise _EndedEarly(f"no vehicle left in the simulation at t={sim.time:.2f} s")
            bar.close()
    except (_Terminated, KeyboardInterrupt) as exc:
        error = f"interrupted: {exc or type(exc).__name__}"
    except _EndedEarly as exc:
        error = f"simulation ended early: {exc}"
    except Exception as exc:  # SUMO or controller failure mid-run: keep what we have
        if rec is None or rec.k == 0:
            shutil.rmtree(stage, ignore_errors=True)
            raise
        error = f"{type(exc).__name__}: {str(exc).strip().splitlines()[0] if str(exc).strip() else ''}"
    finally:
        if old_handler is not None:
            signal.signal(signal.SIGTERM, old_handler)
    wall = time.perf_counter() - wall0
    metrics = _write_outputs(sc, stage, rec, sim, controller, safety, wall, error, guard.summary())
    _move_into_place(stage, out_dir)
    metrics["out_dir"] = str(out_dir)
    return metrics


def _main_thread() -> bool:
    import threading

    return threading.current_thread() is threading.main_thread()


def _write_outputs(sc: Scenario, stage: Path, rec: Recorder, sim: SumoSession, controller: Any,
                   safety: SafetyFilter, wall: float, error: str | None,
                   guard_summary: dict[str, Any]) -> dict[str, Any]:
    traj = rec.trajectories()
    timings = rec.timings()
    m = trajectory_metrics(traj, disturbance_start(sc))
    m.update({
        "collisions": int(sim.collisions),
        "safety_interventions": int(safety.interventions),
        "safety_nonfinite_commands": int(safety.nonfinite),
        "fuel_l": float(np.nansum(traj["fuel_mg_s"][traj["role"] != "head"]) * sc.dt / 1e3 / FUEL_DENSITY_G_PER_L),
        "co2_g": float(np.nansum(traj["co2_mg_s"][traj["role"] != "head"]) * sc.dt / 1e3),
        "controller_ms": timing_summary(timings),
        "teleports": int(sim.teleports),
        "events": sim.events[:1000],
        "n_events": len(sim.events),
        "partial": error is not None,
        "error": error,
        "controller": sc.controller.type,
        "n_vehicles": len(sim.all_ids) - 1,
        "n_cav": int(sim.is_cav_all.sum()),
        "duration_s": float(traj["t"].max()) if len(traj) else 0.0,
        "steps": int(rec.k),
        "wall_s": wall,
        "real_time_factor": (rec.k * sc.dt) / wall if wall > 0 else None,
        "sumo_ms_median": float(np.median(timings["sumo_ms"])) if len(timings) else None,
    })
    if len(timings) and "slack_active" in timings:
        m["slack_active_steps"] = int((timings["slack_active"].astype(float) > 0).sum())
    m.update(controller.summary())
    m.setdefault("solver_failures", 0)
    m.update(guard_summary)
    traj.to_csv(stage / ".trajectories.csv.tmp", index=False, float_format="%.6g")
    os.replace(stage / ".trajectories.csv.tmp", stage / "trajectories.csv")
    if sc.outputs.parquet:
        try:
            traj.to_parquet(stage / ".trajectories.parquet.tmp", index=False)
            os.replace(stage / ".trajectories.parquet.tmp", stage / "trajectories.parquet")
        except ImportError:
            pass  # pyarrow absent: CSV only
    timings.to_csv(stage / "timings.csv", index=False, float_format="%.6g")
    atomic_write_text(stage / "scenario.resolved.yaml", yaml.safe_dump(resolved_dict(sc), sort_keys=False))
    if sc.outputs.plots and len(traj):
        from koopsumo.plots import evolution, time_space

        label = f"{sc.name} — controller {sc.controller.type}"
        time_space(traj, stage / "time_space.png", label)
        evolution(traj, stage / "evolution.png", label)
    m.update(write_network_metrics(stage, traj, 0.0, float(traj["t"].max()) if len(traj) else 0.0))  # netm hook
    atomic_write_text(stage / "metrics.json", json.dumps(m, indent=2, default=_json_default))
    return m


def _json_default(o: Any) -> Any:
    if isinstance(o, (np.integer,)):
        return int(o)
    if isinstance(o, (np.floating,)):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    return str(o)


def _move_into_place(stage: Path, out_dir: Path) -> None:
    """Replace ``out_dir`` by the finished staging folder (one rename)."""
    if out_dir.exists():
        trash = out_dir.parent / f".{out_dir.name}.old-{os.getpid()}"
        os.replace(out_dir, trash)
        os.replace(stage, out_dir)
        shutil.rmtree(trash, ignore_errors=True)
    else:
        out_dir.parent.mkdir(parents=True, exist_ok=True)
        os.replace(stage, out_dir)
