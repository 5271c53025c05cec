"""Per-step recording of the chain into preallocated arrays, then tables."""
from __future__ import annotations

from typing import Any

import numpy as np
import pandas as pd

from koopsumo.observation import Observation

TIMING_KEYS = ("encode_ms", "assemble_ms", "solve_ms", "total_ms")


class Recorder:
    """Collects states by vehicle slot (n_steps x n_vehicles) and controller stats."""

    def __init__(self, all_ids: list[str], roles: list[str], types: list[str], n_steps: int) -> None:
        self.ids, self.roles, self.types = all_ids, roles, types
        self.slot = {v: i for i, v in enumerate(all_ids)}
        shape = (n_steps, len(all_ids))
        self.t = np.full(n_steps, np.nan)
        self.pos, self.speed, self.accel, self.gap = (np.full(shape, np.nan) for _ in range(4))
        self.leader = np.full(shape, -1, dtype=np.int32)
        self.command, self.applied = np.full(shape, np.nan), np.full(shape, np.nan)
        self.fuel, self.co2 = np.full(shape, np.nan), np.full(shape, np.nan)
        self.stats: list[dict[str, Any]] = []
        self.k = 0

    def log(self, obs: Observation, commands: dict[str, float], applied: dict[str, float],
            stats: dict[str, Any], sumo_ms: float, fuel: np.ndarray | None = None,
            co2: np.ndarray | None = None) -> None:
        k = self.k
        s = np.array([self.slot[v] for v in obs.ids])
        self.t[k] = obs.t
        self.pos[k, s], self.speed[k, s], self.accel[k, s] = obs.pos, obs.speed, obs.accel
        self.gap[k, s] = obs.gap
        self.leader[k, s[1:]] = s[:-1]
        for vid, v in commands.items():
            self.command[k, self.slot[vid]] = v
        for vid, v in applied.items():
            self.applied[k, self.slot[vid]] = v
        if fuel is not None:
            self.fuel[k, s], self.co2[k, s] = fuel, co2
        row = {"t": obs.t, **{key: float(stats.get(key, 0.0)) for key in TIMING_KEYS}}
        for key, val in stats.items():
            if key not in row:
                row[key] = val
        row["sumo_ms"] = sumo_ms
        row["n_vehicles"] = len(obs.ids)
        self.stats.append(row)
        self.k += 1

    def trajectories(self) -> pd.DataFrame:
        k = self.k
        n = len(self.ids)
        present = np.isfinite(self.speed[:k])
        tt, ss = np.nonzero(present)
        lead = self.leader[:k][tt, ss]
        lead_speed = np.where(lead >= 0, self.speed[:k][tt, np.maximum(lead, 0)], np.nan)
        df = pd.DataFrame({
            "t": np.round(self.t[:k][tt], 6),
            "id": np.array(self.ids, dtype=object)[ss],
            "role": np.array(self.roles, dtype=object)[ss],
            "type": np.array(self.types, dtype=object)[ss],
            "pos": self.pos[:k][tt, ss],
            "speed": self.speed[:k][tt, ss],
            "accel": self.accel[:k][tt, ss],
            "gap": self.gap[:k][tt, ss],
            "leader": np.where(lead >= 0, np.array(self.ids + [""], dtype=object)[np.where(lead >= 0, lead, n)], ""),
            "leader_speed": lead_speed,
            "command": self.command[:k][tt, ss],
            "applied": self.applied[:k][tt, ss],
            "fuel_mg_s": self.fuel[:k][tt, ss],
            "co2_mg_s": self.co2[:k][tt, ss],
        })
        return df

    def timings(self) -> pd.DataFrame:
        return pd.DataFrame(self.stats)
