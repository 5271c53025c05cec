"""SUMO runs that make data sets, on the one step loop (:func:`koopsumo.runtime.loop.run_loop`).

Each is a controller/recorder pair over a :class:`SessionSource`, which only observes,
applies and steps a :class:`~koopsumo.sim.session.SumoSession`:

- the training-data generator (:func:`koopsumo.sim.generator.run_scenario`): no
  control (:class:`NoControl`), one event per follower (:class:`EventRecorder`);
- DeeP-LCC's data collection (:func:`koopsumo.sim.excitation.collect`): the excitation
  law of that module, the raw state per sample (:class:`SampleRecorder`).

A data set is whole or not made: these runs raise whatever ends them early (no
partial result, as a controller run keeps).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import numpy as np
import pandas as pd

from koopsumo.runtime.loop import run_loop
from koopsumo.runtime.pool import System
from koopsumo.runtime.signals import SignalState

EVENT_COLUMNS = ["event_id", "t", "v", "a", "h", "v_leader", "length", "leader_length", "vtype", "leader_vtype"]


class SessionSource:
    """A SumoSession as the loop's traffic source: one system (the head and the chain).

    Args:
        sim: the session (not started; the loop starts and closes it).
        n_steps: loop steps (default: the session's).
        started: called once SUMO runs, before the first step.
        step_last: step SUMO after the last loop step too; without, the last step only
            observes (a data set's final sample, after which nothing is commanded).
    """

    def __init__(
        self, sim: Any, n_steps: int | None = None, started: Callable[[], None] | None = None, step_last: bool = True
    ) -> None:
        self.sim, self.sc = sim, sim.sc
        self.n_steps = int(sim.n_steps if n_steps is None else n_steps)
        self._started, self._step_last = started, step_last
        self._k = 0

    def __enter__(self) -> SessionSource:
        self.sim.__enter__()
        try:
            if self._started is not None:
                self._started()
        except BaseException:
            self.sim.close()
            raise
        return self

    def __exit__(self, *exc: Any) -> None:
        self.sim.__exit__(*exc)

    def observe(self) -> list[System]:
        return [System("platoon", self.sim.observe())]

    def apply(self, applied: dict[str, float]) -> None:
        self.sim.apply(applied)

    def extras(self, systems: list[System]) -> None:
        return None

    def step(self) -> None:
        self._k += 1
        if self._step_last or self._k < self.n_steps:
            self.sim.step()

    def finished(self) -> bool:
        return False


class NoControl:
    """The controller of a run whose drivers are SUMO's own: nothing is commanded."""

    def act(self, systems: list[System]) -> dict[str, float]:
        return {}


def run_pair(source: SessionSource, controller: Any, rec: Any) -> None:
    """Run ``source`` to its end under ``controller`` into ``rec``; raises what ends it early."""
    run_loop(source, rec, SignalState(), progress=False, controller=controller, partial=False)


class EventRecorder:
    """The generator's events: at every step on which the whole chain is present, one
    row per follower (its speed, acceleration, gap and its leader's speed)."""

    def __init__(self, sim: Any) -> None:
        self.n_veh = len(sim.all_ids)
        self.slot, self.length, self.vtype = sim.slot, sim.length_all, sim.vtype_all
        self.rows: dict[str, list[np.ndarray]] = {k: [] for k in ("t", "v", "a", "h", "vl", "slot")}
        self.k = 0

    def record(
        self, source: Any, systems: list[System], applied: dict, extras: Any, act_ms: float, sumo_ms: float
    ) -> None:
        obs = systems[0].obs
        self.k += 1
        if len(obs.ids) != self.n_veh:
            return
        slots = np.array([self.slot[v] for v in obs.ids])
        self.rows["t"].append(np.full(self.n_veh - 1, obs.t))
        self.rows["v"].append(obs.speed[1:])
        self.rows["a"].append(obs.accel[1:])
        self.rows["h"].append(obs.gap[1:])
        self.rows["vl"].append(obs.speed[:-1])
        self.rows["slot"].append(slots[1:] * 1000 + slots[:-1])

    def events(self, name: str) -> pd.DataFrame:
        """The rows of the events format (:mod:`koopsumo.data.events`) of scenario ``name``,
        by event and time, each event's time from 0."""
        if not self.rows["t"]:
            return pd.DataFrame(columns=EVENT_COLUMNS)
        cat = {k: np.concatenate(v) for k, v in self.rows.items()}
        follower, leader = cat["slot"] // 1000, cat["slot"] % 1000
        df = pd.DataFrame(
            {
                "event_id": [f"sumo:{name}:{f}-{l}" for f, l in zip(follower, leader, strict=False)],
                "t": cat["t"],
                "v": cat["v"],
                "a": cat["a"],
                "h": cat["h"],
                "v_leader": cat["vl"],
                "length": self.length[follower],
                "leader_length": self.length[leader],
                "vtype": [self.vtype[f] for f in follower],
                "leader_vtype": [self.vtype[l] for l in leader],
            }
        )
        df = df.sort_values(["event_id", "t"], kind="stable")
        df["t"] = df["t"] - df.groupby("event_id")["t"].transform("min")
        return df.reset_index(drop=True)


class SampleRecorder:
    """DeeP-LCC's raw samples: speeds, gaps and realised accelerations of the whole
    chain (head first), one row per loop step."""

    def __init__(self, n_samples: int, n_vehicles: int) -> None:
        self.v = np.zeros((n_samples, n_vehicles))
        self.h = np.zeros((n_samples, n_vehicles))
        self.accel = np.zeros((n_samples, n_vehicles))
        self.k = 0

    def record(
        self, source: Any, systems: list[System], applied: dict, extras: Any, act_ms: float, sumo_ms: float
    ) -> None:
        obs = systems[0].obs
        self.v[self.k], self.h[self.k], self.accel[self.k] = obs.speed, obs.gap, obs.accel
        self.k += 1
