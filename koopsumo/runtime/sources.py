"""Traffic sources of the step loop: the generated platoon, or the user's network.

A source owns the SUMO session and the :class:`~koopsumo.runtime.pool.ControllerPool`
and gives the loop (:func:`koopsumo.runtime.loop.run_loop`) the same few steps:

    source.prepare(folder, fcd_path, gui)     # files SUMO needs (no SUMO yet)
    with source:                               # SUMO running
        systems = source.observe()             # one Observation per system
        applied = source.pool.act(systems)     # guard -> controller -> safety filter
        source.apply(applied); source.step()
        rec.record(source, ...)                # the Recorder: source.record builds the rows
        if source.finished(): break

- :class:`PlatoonSource`: the generated single-lane road, one system (the head and the
  platoon behind it).
- :class:`NetworkSource`: your own SUMO scenario (``sumo:`` section): local systems per
  lane (:mod:`koopsumo.sim.systems`), found anew every step.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.metrics import trajectory_metrics
from koopsumo.runtime.network import NetworkControl
from koopsumo.runtime.outputs import write_table
from koopsumo.runtime.pool import ControllerPool, System
from koopsumo.runtime.recorder import TIMING_KEYS, Recorder
from koopsumo.sim.external import ExternalSession, prepare_run_files, run_window
from koopsumo.sim.network import HEAD_ID
from koopsumo.sim.session import SumoSession
from koopsumo.sim.systems import TrafficState

log = logging.getLogger("koopsumo")
PLATOON_COLUMNS = [
    "t",
    "id",
    "role",
    "type",
    "pos",
    "speed",
    "accel",
    "gap",
    "leader",
    "leader_speed",
    "command",
    "applied",
    "fuel_mg_s",
    "co2_mg_s",
]
NETWORK_COLUMNS = ["t", "id", "role", "type", "speed", "accel", "gap", "leader_speed", "fuel_mg_s", "co2_mg_s"]


class EndedEarly(Exception):
    """The simulation cannot go on (the head left, no vehicle is left)."""


def make_source(sc: Any, controller: Any = None) -> PlatoonSource | NetworkSource:
    """The scenario's traffic source; its controller is built now (ConfigError early)."""
    return NetworkSource(sc, controller) if sc.sumo is not None else PlatoonSource(sc, controller)


class _Source:
    sim: Any
    pool: ControllerPool
    n_steps: int

    def __enter__(self) -> Any:
        try:
            self.sim.__enter__()
            self.started()
        except BaseException:  # e.g. a vehicle that did not depart: SUMO is closed again
            self.sim.close()
            raise
        return self

    def __exit__(self, *exc: Any) -> None:
        self.sim.__exit__(*exc)

    def started(self) -> None:
        pass


class PlatoonSource(_Source):
    """The generated road: head + platoon, one system keyed ``platoon``."""

    kind = "platoon"
    empty_columns = PLATOON_COLUMNS

    def __init__(self, sc: Any, controller: Any = None) -> None:
        self.sc = sc
        self.pool = ControllerPool(sc, controller=controller)

    def prepare(self, folder: Path, fcd_path: Path | None = None, gui: bool = False) -> None:
        self.sim = SumoSession(self.sc, folder, fcd_path=fcd_path, gui=gui)
        self.n_steps = self.sim.n_steps
        roles = ["head"] + [rv.role for rv in self.sim.platoon]
        self.role = dict(zip(self.sim.all_ids, roles, strict=False))
        self.vtype = dict(zip(self.sim.all_ids, self.sim.vtype_all, strict=False))

    def started(self) -> None:
        if self.pool.drives:
            self.sim.take_control()

    def observe(self) -> list[System]:
        obs = self.sim.observe()
        if not obs.ids or obs.ids[0] != HEAD_ID:
            raise EndedEarly(f"head vehicle left the simulation at t={obs.t:.2f} s")
        return [System("platoon", obs, list(range(len(obs.ids))))]

    def apply(self, applied: dict[str, float]) -> None:
        self.sim.apply(applied)

    def step(self) -> None:
        self.sim.step()

    def finished(self) -> bool:
        if self.sim.vehicles_left() == 0:
            raise EndedEarly(f"no vehicle left in the simulation at t={self.sim.time:.2f} s")
        return False

    def record(
        self,
        rec: Recorder,
        systems: list[System],
        applied: dict[str, float],
        extras: tuple[np.ndarray, np.ndarray],
        act_ms: float,
        sumo_ms: float,
    ) -> None:
        obs = systems[0].obs
        n, ids = len(obs.ids), list(obs.ids)
        raw = self.pool.last_raw
        lead_speed = np.full(n, np.nan)
        lead_speed[1:] = obs.speed[:-1]
        cols = {
            "t": np.full(n, round(obs.t, 6)),
            "id": np.array(ids, dtype=object),
            "role": np.array([self.role[v] for v in ids], dtype=object),
            "type": np.array([self.vtype[v] for v in ids], dtype=object),
            "pos": obs.pos,
            "speed": obs.speed,
            "accel": obs.accel,
            "gap": obs.gap,
            "leader": np.array([""] + ids[:-1], dtype=object),
            "leader_speed": lead_speed,
            "command": np.array([raw.get(v, np.nan) for v in ids], dtype=float),
            "applied": np.array([applied.get(v, np.nan) for v in ids], dtype=float),
            "fuel_mg_s": extras[0],
            "co2_mg_s": extras[1],
        }
        st = dict(self.pool.last_system_stats[0]) if self.pool.last_system_stats else {}
        st.setdefault("total_ms", act_ms)
        safety = st.pop("safety_interventions", 0)
        st["act_ms"], st["safety_interventions"] = act_ms, safety
        row = {"t": obs.t, **{k: float(st.get(k, 0.0)) for k in TIMING_KEYS}}
        row.update({k: v for k, v in st.items() if k not in row})
        row["sumo_ms"], row["n_vehicles"] = sumo_ms, n
        rec.add(cols, row)

    def extras(self, systems: list[System]) -> tuple[np.ndarray, np.ndarray]:
        """Fuel [mg/s] and CO2 [mg/s] per vehicle of the observation, read after apply."""
        return self.sim.fuel_co2(systems[0].obs.ids)

    # ---- run summary -----------------------------------------------------------------
    def fuel_rows(self, traj: pd.DataFrame) -> pd.Series:
        """Rows whose fuel counts (the followers; the head is the disturbance)."""
        return traj["role"] != "head"

    def metrics(self, traj: pd.DataFrame, timings: pd.DataFrame) -> dict[str, Any]:
        m = trajectory_metrics(traj, float(getattr(self.sc.head, "t_start", 0.0)))
        m.update(
            {
                "n_vehicles": len(self.sim.all_ids) - 1,
                "n_cav": int(self.sim.is_cav_all.sum()),
                "duration_s": float(traj["t"].max()) if len(traj) else 0.0,
            }
        )
        return m

    def summary(self, rec: Recorder) -> dict[str, Any]:
        m = dict(self.pool.controller_summary())
        m.setdefault("solver_failures", 0)
        m.update(self.pool.guard.summary())
        m["warnings"] = list(m.get("warnings") or []) + self.sc.head.warnings(self.sc)
        return m

    def resolved_duration(self) -> float | None:
        return None

    def write_tables(self, stage: Path, rec: Recorder, plots: bool, traj: pd.DataFrame) -> None:
        if plots and len(traj):
            from koopsumo.plots import evolution, time_space  # matplotlib only when plotting

            label = f"{self.sc.name} — controller {self.sc.controller.type}"
            time_space(traj, stage / "time_space.png", label)
            evolution(traj, stage / "evolution.png", label)

    def warnings(self) -> list[str]:
        return []


class NetworkSource(_Source):
    """Your own SUMO scenario: local systems per lane, via :class:`NetworkControl`."""

    kind = "network"
    empty_columns = NETWORK_COLUMNS

    def __init__(self, sc: Any, controller: Any = None) -> None:
        self.sc = sc
        self.control = NetworkControl(sc, controller=controller)  # ConfigError (params, model) now
        self.pool = self.control.pool
        self.begin, self.duration = run_window(sc)  # ConfigError (inputs, warmup) now

    def prepare(self, folder: Path, fcd_path: Path | None = None, gui: bool = False) -> None:
        self.files = prepare_run_files(self.sc, folder)
        for w in self.files.warnings:
            log.warning("warning: %s", w)
        self.sim = ExternalSession(self.sc, self.files, fcd_path=fcd_path, gui=gui)
        self.n_steps = self.sim.n_steps

    def observe(self) -> list[Any]:
        return self.control.observe(self.sim.traci)

    def apply(self, applied: dict[str, float]) -> None:
        self.control.apply(self.sim.traci, applied)

    def extras(self, systems: list[Any]) -> dict[str, np.ndarray]:
        """x, y [m], fuel [mg/s], CO2 [mg/s] per vehicle present, read after apply."""
        return self.sim.extras(self._state().ids)

    def _state(self) -> TrafficState:
        """The network control's traffic state (set by its first ``observe``)."""
        st = self.control.state
        assert st is not None, "the traffic state is read after the first observe()"
        return st

    def step(self) -> None:
        self.sim.step()

    def finished(self) -> bool:
        return self.sim.finished()

    def record(
        self,
        rec: Recorder,
        systems: list[Any],
        applied: dict[str, float],
        extras: dict[str, np.ndarray],
        act_ms: float,
        sumo_ms: float,
    ) -> None:
        kc, st = self.control, self._state()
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
        lead, info = st.leader, kc.reader.info
        ids = np.array(st.ids + [""], dtype=object)
        cols = {
            "t": np.full(n, round(st.t, 6)),
            "id": np.array(st.ids, dtype=object),
            "role": np.where(st.is_cav, "cav", "hdv"),
            "type": [info[v].model_class for v in st.ids],
            "vtype": [info[v].sumo_type for v in st.ids],
            "vclass": [info[v].vclass for v in st.ids],
            "lane": st.lane,
            "pos": st.lane_pos,
            "x": extras["x"],
            "y": extras["y"],
            "speed": st.speed,
            "accel": st.accel,
            "gap": st.gap,
            "leader": ids[np.where(lead >= 0, lead, n)],
            "leader_speed": np.where(lead >= 0, st.speed[np.maximum(lead, 0)], np.nan),
            "system": sys_key,
            "system_role": sys_role,
            "controlled": np.array([v in applied for v in st.ids], dtype=np.int8),
            "command": np.array([kc.last_raw.get(v, np.nan) for v in st.ids], dtype=float),
            "applied": np.array([applied.get(v, np.nan) for v in st.ids], dtype=float),
            "fuel_mg_s": extras["fuel_mg_s"],
            "co2_mg_s": extras["co2_mg_s"],
        }
        stats = kc.last_stats
        timing = {
            "t": st.t,
            **{k: float(stats.get(k, 0.0)) for k in TIMING_KEYS},
            "act_ms": act_ms,
            "sumo_ms": sumo_ms,
            **{k: int(stats.get(k, 0)) for k in ("solver_failed", "slack_active", "fallback", "safety_interventions")},
            "n_systems": len(systems),
            "n_vehicles": n,
        }
        rec.add(cols, timing, systems=self._systems_row(systems))

    def _systems_row(self, systems: list[Any]) -> dict[str, Any]:
        kc, st = self.control, self._state()
        sizes = [len(s.members) - 1 for s in systems]
        return {
            "t": st.t,
            "n_vehicles": len(st.ids),
            "n_cav": int(st.is_cav.sum()),
            "n_cav_eligible": int(st.eligible.sum()),
            "n_systems": len(systems),
            "n_in_systems": int(sum(sizes)),
            "n_cav_in_systems": int(sum(int(s.obs.is_cav.sum()) for s in systems)),
            "n_multi_cav_systems": int(sum(int(s.obs.is_cav.sum()) > 1 for s in systems)),
            "mean_system_size": float(np.mean(sizes)) if sizes else 0.0,
            "n_controlled": len(kc.controlled),
            "formed": kc.formed_now,
            "dissolved": kc.dissolved_now,
        }

    # ---- run summary -----------------------------------------------------------------
    def fuel_rows(self, traj: pd.DataFrame) -> pd.Series:
        return pd.Series(True, index=traj.index)

    def metrics(self, traj: pd.DataFrame, timings: pd.DataFrame) -> dict[str, Any]:
        t_from = self.begin + self.sc.sumo.warmup
        m = trajectory_metrics(traj, t_from)
        after = traj[traj["t"] >= t_from - 1e-9]
        per = after.groupby("id")["speed"].std(ddof=0)
        m.update(
            {
                "v_std_mean_per_vehicle": float(per.mean()) if len(per) else None,
                "accel_std": float(after["accel"].std(ddof=0)) if len(after) else None,
                "emergency_stops_sumo": int(self.sim.emergency_stops),
                "source": "sumo",
                "sumocfg": "run.sumocfg",
                "begin_s": self.begin,
                "metrics_from_s": t_from,
                "n_vehicles": int(traj["id"].nunique()) if len(traj) else 0,
                "n_cav": int(traj.loc[traj["role"] == "cav", "id"].nunique()) if len(traj) else 0,
                "departed": int(self.sim.departed),
                "arrived": int(self.sim.arrived),
                "duration_s": float(traj["t"].max() - self.begin) if len(traj) else 0.0,
            }
        )
        return m

    def summary(self, rec: Recorder) -> dict[str, Any]:
        summ = self.control.summary()
        sysdf = rec.table("systems")
        busy = sysdf["n_systems"] > 0 if len(sysdf) else pd.Series(dtype=bool)
        return {
            "solver_failures": summ.pop("solver_failures"),
            "n_systems_max": int(sysdf["n_systems"].max()) if len(sysdf) else 0,
            "n_systems_mean": float(sysdf["n_systems"].mean()) if len(sysdf) else 0.0,
            "mean_system_size": float(sysdf.loc[busy, "mean_system_size"].mean()) if busy.any() else 0.0,
            **summ,
            "warnings": self.files.warnings + self.control.warnings(),
        }

    def resolved_duration(self) -> float | None:
        return self.files.duration

    def write_tables(self, stage: Path, rec: Recorder, plots: bool, traj: pd.DataFrame) -> None:
        sysdf = rec.table("systems")
        write_table(sysdf, stage / "systems.csv")
        if plots and len(sysdf):
            from koopsumo.plots import systems_plot  # matplotlib only when plotting

            systems_plot(sysdf, stage / "systems.png", f"{self.sc.name} — controller {self.sc.controller.type}")

    def warnings(self) -> list[str]:
        return self.control.warnings()
