"""What a run records of its traffic source, and the source's own metrics and tables.

The traffic sources (:mod:`koopsumo.runtime.sources`) only observe, apply and step;
the output side reads them. One recorder per kind of source:

- :class:`PlatoonRecorder` (the generated road): one row per vehicle and step
  (:data:`PLATOON_COLUMNS`), the platoon's metrics (fuel counted for the followers);
- :class:`NetworkRecorder` (your own SUMO scenario): one row per vehicle and step
  (:data:`NETWORK_COLUMNS` and more), one ``systems`` row per step (systems.csv),
  metrics from the end of the warm-up.

Each is a :class:`~koopsumo.runtime.recorder.Recorder` (the tables) with what
:mod:`koopsumo.runtime.summary` asks of a run: :meth:`metrics`, :meth:`fuel_rows`,
:meth:`summary`, :meth:`write_tables`, :meth:`resolved_duration`.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.metrics import trajectory_metrics
from koopsumo.runtime.outputs import write_table
from koopsumo.runtime.recorder import TIMING_KEYS, Recorder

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


def recorder_for(source: Any) -> RunRecorder:
    """The run recorder of ``source`` (by its ``kind``: ``platoon`` or ``network``)."""
    return NetworkRecorder(source) if source.kind == "network" else PlatoonRecorder(source)


class PlatoonRecorder(Recorder):
    """The generated road's rows: head + platoon, one system; reads ``source.sim`` and
    ``source.pool``."""

    def __init__(self, source: Any) -> None:
        super().__init__(PLATOON_COLUMNS)
        self.source, self.sc = source, source.sc
        self._role: dict[str, str] | None = None
        self._vtype: dict[str, str] = {}

    def _roles(self) -> dict[str, str]:
        """Role per vehicle id (``head`` and the platoon's), read once SUMO runs."""
        if self._role is None:
            sim = self.source.sim
            roles = ["head"] + [rv.role for rv in sim.platoon]
            self._role = dict(zip(sim.all_ids, roles, strict=False))
            self._vtype = dict(zip(sim.all_ids, sim.vtype_all, strict=False))
        return self._role

    def record(self, source: Any, systems: list, applied: dict, extras: Any, act_ms: float, sumo_ms: float) -> None:
        obs = systems[0].obs
        n, ids = len(obs.ids), list(obs.ids)
        role, pool = self._roles(), source.pool
        raw = pool.last_raw
        lead_speed = np.full(n, np.nan)
        lead_speed[1:] = obs.speed[:-1]
        cols = {
            "t": np.full(n, round(obs.t, 6)),
            "id": np.array(ids, dtype=object),
            "role": np.array([role[v] for v in ids], dtype=object),
            "type": np.array([self._vtype[v] for v in ids], dtype=object),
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
        st = dict(pool.last_system_stats[0]) if pool.last_system_stats else {}
        st.setdefault("total_ms", act_ms)
        safety = st.pop("safety_interventions", 0)
        st["act_ms"], st["safety_interventions"] = act_ms, safety
        row = {"t": obs.t, **{k: float(st.get(k, 0.0)) for k in TIMING_KEYS}}
        row.update({k: v for k, v in st.items() if k not in row})
        row["sumo_ms"], row["n_vehicles"] = sumo_ms, n
        self.add(cols, row)

    # ---- run summary -----------------------------------------------------------------
    def fuel_rows(self, traj: pd.DataFrame) -> pd.Series:
        """Rows whose fuel counts (the followers; the head is the disturbance)."""
        return traj["role"] != "head"

    def metrics(self, traj: pd.DataFrame, timings: pd.DataFrame) -> dict[str, Any]:
        sim = self.source.sim
        m = trajectory_metrics(traj, float(getattr(self.sc.head, "t_start", 0.0)))
        m.update(
            {
                "n_vehicles": len(sim.all_ids) - 1,
                "n_cav": int(sim.is_cav_all.sum()),
                "duration_s": float(traj["t"].max()) if len(traj) else 0.0,
            }
        )
        return m

    def summary(self) -> dict[str, Any]:
        pool = self.source.pool
        m = dict(pool.controller_summary())
        m.setdefault("solver_failures", 0)
        m.update(pool.guard.summary())
        m["warnings"] = list(m.get("warnings") or []) + self.sc.head.warnings(self.sc)
        return m

    def resolved_duration(self) -> float | None:
        return None

    def write_tables(self, stage: Path, plots: bool, traj: pd.DataFrame) -> None:
        if plots and len(traj):
            from koopsumo.plots import evolution, time_space  # matplotlib only when plotting

            label = f"{self.sc.name} — controller {self.sc.controller.type}"
            time_space(traj, stage / "time_space.png", label)
            evolution(traj, stage / "evolution.png", label)


class NetworkRecorder(Recorder):
    """Your network's rows: every vehicle present, its local system; reads the source's
    traffic state (``source.state()``), ``source.control``, ``source.sim``, ``source.files``."""

    def __init__(self, source: Any) -> None:
        super().__init__(NETWORK_COLUMNS)
        self.source, self.sc = source, source.sc

    def record(self, source: Any, systems: list, applied: dict, extras: Any, act_ms: float, sumo_ms: float) -> None:
        kc, st = source.control, source.state()
        n = len(st.ids)
        sys_key, sys_role = _system_columns(systems, n)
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
        self.add(cols, timing, systems=self._systems_row(systems))

    def _systems_row(self, systems: list[Any]) -> dict[str, Any]:
        kc, st = self.source.control, self.source.state()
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
        begin, sim = self.source.begin, self.source.sim
        t_from = begin + self.sc.sumo.warmup
        m = trajectory_metrics(traj, t_from)
        after = traj[traj["t"] >= t_from - 1e-9]
        per = after.groupby("id")["speed"].std(ddof=0)
        m.update(
            {
                "v_std_mean_per_vehicle": float(per.mean()) if len(per) else None,
                "accel_std": float(after["accel"].std(ddof=0)) if len(after) else None,
                "emergency_stops_sumo": int(sim.emergency_stops),
                "source": "sumo",
                "sumocfg": "run.sumocfg",
                "begin_s": begin,
                "metrics_from_s": t_from,
                "n_vehicles": int(traj["id"].nunique()) if len(traj) else 0,
                "n_cav": int(traj.loc[traj["role"] == "cav", "id"].nunique()) if len(traj) else 0,
                "departed": int(sim.departed),
                "arrived": int(sim.arrived),
                "duration_s": float(traj["t"].max() - begin) if len(traj) else 0.0,
            }
        )
        return m

    def summary(self) -> dict[str, Any]:
        control = self.source.control
        summ = control.summary()
        sysdf = self.table("systems")
        busy = sysdf["n_systems"] > 0 if len(sysdf) else pd.Series(dtype=bool)
        return {
            "solver_failures": summ.pop("solver_failures"),
            "n_systems_max": int(sysdf["n_systems"].max()) if len(sysdf) else 0,
            "n_systems_mean": float(sysdf["n_systems"].mean()) if len(sysdf) else 0.0,
            "mean_system_size": float(sysdf.loc[busy, "mean_system_size"].mean()) if busy.any() else 0.0,
            **summ,
            "warnings": self.source.files.warnings + control.warnings(),
        }

    def resolved_duration(self) -> float | None:
        return self.source.files.duration

    def write_tables(self, stage: Path, plots: bool, traj: pd.DataFrame) -> None:
        sysdf = self.table("systems")
        write_table(sysdf, stage / "systems.csv")
        if plots and len(sysdf):
            from koopsumo.plots import systems_plot  # matplotlib only when plotting

            systems_plot(sysdf, stage / "systems.png", f"{self.sc.name} — controller {self.sc.controller.type}")


def _system_columns(systems: list[Any], n: int) -> tuple[np.ndarray, np.ndarray]:
    """Per vehicle present: the key of its local system and its role there (``head``,
    ``cav``, ``hdv``; empty outside every system)."""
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
    return sys_key, sys_role


#: a run's recorder, either kind
RunRecorder = PlatoonRecorder | NetworkRecorder
